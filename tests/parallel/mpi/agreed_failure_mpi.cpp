// Failures agreed by every rank (parallel/agreed_failure.hpp), on 2, 3 and 4 ranks: whichever
// ranks fail, every rank throws the same AgreedFailure, the lowest failing rank's message, and
// none waits for another; nothing thrown, nothing agreed.
#include <gtest/gtest.h>

#include <string>

#include "macromd/core/instability_error.hpp"
#include "macromd/parallel/agreed_failure.hpp"

namespace macromd {
namespace {

const Communicator& comm() { return Communicator::world(); }

// What every rank caught from run_agreed when the ranks in `failing` (bits) throw.
struct Caught {
  bool thrown = false;
  std::string message;
  bool unstable = false;
  int rank = -1;
};
Caught agree_with_failing(unsigned failing, bool instability) {
  Caught caught;
  try {
    run_agreed(comm(), [&] {
      if (!(failing & (1u << comm().rank()))) return;
      const std::string what = "broke on " + std::to_string(comm().rank());
      if (instability) throw InstabilityError(what);
      throw RunError(what);
    });
  } catch (const AgreedFailure& e) {
    caught = {true, e.what(), e.unstable, e.rank};
  }
  return caught;
}

TEST(AgreedFailureMpi, NothingThrownNothingAgreed) {
  EXPECT_FALSE(agree_with_failing(0, false).thrown);
}

TEST(AgreedFailureMpi, EveryRankThrowsTheLowestFailingRanksError) {
  const int n = comm().size();
  for (unsigned failing = 1; failing < (1u << n); ++failing)
    for (const bool instability : {false, true}) {
      const Caught c = agree_with_failing(failing, instability);
      int first = 0;
      while (!(failing & (1u << first))) ++first;
      ASSERT_TRUE(c.thrown) << "failing ranks " << failing;
      EXPECT_EQ(c.rank, first);
      EXPECT_EQ(c.unstable, instability);
      const std::string said = "broke on " + std::to_string(first);
      EXPECT_EQ(c.message, first == 0 ? said
                                      : "on rank " + std::to_string(first) + " of " +
                                            std::to_string(n) + ": " + said);
    }
}

TEST(AgreedFailureMpi, AFailureOnRankZeroAloneEndsTheOthersToo) {
  const Caught c = agree_with_failing(1u, false);
  EXPECT_TRUE(c.thrown);
  EXPECT_EQ(c.message, "broke on 0");
}

}  // namespace
}  // namespace macromd
