// The bytes step operations save their state in: values come back as written, and a state
// that is cut short or belongs to another operation is refused with a RunError, not misread.
#include "macromd/core/state_stream.hpp"

#include <gtest/gtest.h>

#include "macromd/core/vec.hpp"

namespace macromd {
namespace {

TEST(StateStream, ValuesComeBackAsWritten) {
  StateWriter out;
  out.tag("demo");
  out.put(std::int64_t{-42});
  out.put(0.1 + 0.2);  // not a round number: bits must survive
  out.put(true);
  out.put(Vec<3>{{1.5, -2.0, 1e-300}});
  out.put_vector(std::vector<char>{1, 0, 1});
  out.put_string("slab");
  StateReader in(out.bytes());
  in.expect("demo");
  EXPECT_EQ(in.get<std::int64_t>(), -42);
  EXPECT_EQ(in.get<double>(), 0.1 + 0.2);
  EXPECT_TRUE(in.get<bool>());
  const auto v = in.get<Vec<3>>();
  EXPECT_EQ(v[0], 1.5);
  EXPECT_EQ(v[1], -2.0);
  EXPECT_EQ(v[2], 1e-300);
  EXPECT_EQ(in.get_vector<char>(), (std::vector<char>{1, 0, 1}));
  EXPECT_EQ(in.get_string(), "slab");
  EXPECT_TRUE(in.at_end());
}

TEST(StateStream, ShortStateIsARunError) {
  StateWriter out;
  out.put(1.0);
  const std::string cut = out.bytes().substr(0, 5);
  StateReader in(cut);
  EXPECT_THROW((void)in.get<double>(), RunError);
}

TEST(StateStream, ListLongerThanTheStateIsARunError) {
  StateWriter out;
  out.put<std::uint64_t>(1000000);  // a length with nothing after it
  StateReader in(out.bytes());
  EXPECT_THROW((void)in.get_vector<double>(), RunError);
}

TEST(StateStream, AnotherOperationsStateIsARunError) {
  StateWriter out;
  out.tag("langevin");
  StateReader in(out.bytes());
  try {
    in.expect("velocity_rescale");
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("'velocity_rescale', found 'langevin'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace macromd
