// The trajectory formats are one table (io/trajectory_factory.cpp): the parser's choices are
// exactly its rows, and every row makes a writer of its own kind in 2D and 3D.
#include "macromd/io/trajectory_factory.hpp"

#include <gtest/gtest.h>

#include "macromd/core/error.hpp"
#include "macromd/scenario/schema.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

TEST(TrajectoryFormats, TheSchemaOffersExactlyTheFactorysFormats) {
  EXPECT_EQ(schema_choices("output.trajectory", "format"), trajectory_format_names());
}

TEST(TrajectoryFormats, EveryFormatMakesAWriterInBothDimensions) {
  testing::TempDir dir("macromd_formats");
  for (const std::string& name : trajectory_format_names()) {
    OutputSpec spec;
    spec.format = name;
    spec.every = 10;
    spec.columns = {"id", "species", "position", "velocity"};
    EXPECT_NE(make_trajectory_writer<2>(spec, dir.file(name + "-2d")), nullptr) << name;
    EXPECT_NE(make_trajectory_writer<3>(spec, dir.file(name + "-3d")), nullptr) << name;
  }
}

TEST(TrajectoryFormats, AnExtensionTheFormatNeedsIsRequired) {
  OutputSpec spec;
  spec.format = "vtu";
  spec.every = 10;
  spec.options["file"] = "\"frames.vtk\"";
  try {
    (void)trajectory_file(spec);
    FAIL() << "a vtu file not ending in .pvd was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "vtu trajectory file 'frames.vtk' must end in .pvd");
  }
}

}  // namespace
}  // namespace macromd
