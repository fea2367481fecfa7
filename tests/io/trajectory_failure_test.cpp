// Trajectory writers when the disk says no: an unwritable run directory, a full disk (/dev/full
// behind the file the writer opens), and a file-size limit hit in the middle of a frame
// (setrlimit(RLIMIT_FSIZE) in a forked child). Each gives a RunError naming the file, and no file
// is ever left under its final name half-written.
#include <gtest/gtest.h>

#include <functional>

#include "io/trajectory_test_support.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/extxyz_trajectory.hpp"
#include "macromd/io/h5md_trajectory.hpp"
#include "macromd/io/lammps_data_trajectory.hpp"
#include "macromd/io/lammps_dump.hpp"
#include "macromd/io/trajectory_factory.hpp"
#include "macromd/io/vtu_writer.hpp"
#include "support/file_size_limit.hpp"

namespace macromd {
namespace {

using namespace trajectory_test;
using Q = TrajectoryQuantity;

const std::vector<Q> kColumns = {Q::kId, Q::kSpecies, Q::kPosition, Q::kVelocity, Q::kForce};

// A system with forces, energies and whole-step velocities as the engine leaves them on a
// tallied step, to call observe() on directly.
struct Prepared {
  System<2> system;
  std::array<std::vector<double>, 2> velocity;
  [[nodiscard]] StepInfo<2> info() const {
    StepInfo<2> i;
    i.velocity = &velocity;
    return i;
  }
};

[[nodiscard]] Prepared prepared_system() {
  RunResult<2> run = run_with(small_system_2d(), {}, 10, 10);
  Prepared p{std::move(run.final_system), {}};
  for (int d = 0; d < 2; ++d)
    p.velocity[d].assign(p.system.particles.v[d].begin(),
                         p.system.particles.v[d].begin() +
                             static_cast<std::ptrdiff_t>(p.system.particles.n_local()));
  return p;
}

template <class F>
void expect_run_error_naming(F&& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

[[nodiscard]] OutputSpec spec(const std::string& format) {
  OutputSpec s;
  s.format = format;
  s.every = 1;
  s.columns = {"id", "position"};
  return s;
}

TEST(TrajectoryFailure, UnwritableRunDirectoryGivesRunError) {
  TempDir dir;
  // Root may write anywhere whatever the permissions; a regular file where a folder must be
  // stops everyone.
  { std::ofstream(dir.file("not_a_folder")) << "x"; }
  const std::string run_dir = dir.file("not_a_folder/run");
  for (const std::string format : {"extxyz", "lammps-dump", "vtu", "h5md", "lammps-data"}) {
    SCOPED_TRACE(format);
    expect_run_error_naming([&] { (void)make_trajectory_writer<2>(spec(format), run_dir); },
                            "not_a_folder");
  }
  expect_run_error_naming(
      [&] { ExtxyzTrajectory<2>(1, dir.file("not_a_folder/t.extxyz"), kColumns); },
      "t.extxyz.part");
  expect_run_error_naming(
      [&] { LammpsDumpTrajectory<2>(1, dir.file("not_a_folder/t.dump"), kColumns); },
      "t.dump.part");
  expect_run_error_naming(
      [&] {
        VtuTrajectory<2>(1, dir.file("not_a_folder/t.pvd"), dir.file("not_a_folder/t"), "t",
                         kColumns);
      },
      "not_a_folder/t");
  expect_run_error_naming([&] { H5mdTrajectory<2>(1, dir.file("not_a_folder/t.h5"), kColumns, 0); },
                          "t.h5.part");
  expect_run_error_naming(
      [&] { LammpsDataTrajectory<2>(1, dir.file("not_a_folder/data"), false, kColumns); },
      "not_a_folder/data");
  // The file to create is taken by a folder.
  fs::create_directories(dir.file("taken/trajectory.dump.part"));
  expect_run_error_naming(
      [&] { (void)make_trajectory_writer<3>(spec("lammps-dump"), dir.file("taken")); },
      "trajectory.dump.part");
}

TEST(TrajectoryFailure, FullDiskGivesRunErrorAndNoFileUnderItsFinalName) {
  TempDir dir;
  const Prepared p = prepared_system();
  const struct {
    std::string name;
    std::function<std::unique_ptr<Observer<2>>(const std::string&)> make;
  } appended[] = {
      {"trajectory.extxyz",
       [](const std::string& path) {
         return std::make_unique<ExtxyzTrajectory<2>>(1, path, kColumns);
       }},
      {"trajectory.dump",
       [](const std::string& path) {
         return std::make_unique<LammpsDumpTrajectory<2>>(1, path, kColumns);
       }},
  };
  for (const auto& [name, make] : appended) {
    SCOPED_TRACE(name);
    const std::string path = dir.file(name);
    fs::create_symlink("/dev/full", path + ".part");  // the writer opens /dev/full
    const std::unique_ptr<Observer<2>> writer = make(path);
    expect_run_error_naming([&] { writer->observe(p.system, p.info()); }, name);
    expect_run_error_naming([&] { writer->observe(p.system, p.info()); }, name);  // stays failed
    writer->finish(p.system);  // a failed file is not renamed
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::is_symlink(path + ".part"));
  }

  fs::create_directories(dir.file("frames"));
  const std::string frame = dir.file("frames/" + vtu_frame_name(p.system.step));
  fs::create_symlink("/dev/full", frame + ".tmp");
  VtuTrajectory<2> vtu(1, dir.file("frames.pvd"), dir.file("frames"), "frames", kColumns);
  expect_run_error_naming([&] { vtu.observe(p.system, p.info()); }, vtu_frame_name(p.system.step));
  EXPECT_FALSE(fs::exists(frame));
  EXPECT_FALSE(fs::is_symlink(frame + ".tmp")) << "the temporary file must be removed";
  EXPECT_FALSE(fs::exists(dir.file("frames.pvd"))) << "a failed frame must not be listed";
  EXPECT_TRUE(vtu.frames().empty());
}

using testing::ChildResult;
using testing::in_child_with_file_limit;

// Three frames into a file limited to one and a half: the second stops half-way.
template <class Writer>
void expect_limit_leaves_part_file(const Prepared& p, const TempDir& dir, const std::string& name,
                                   const std::string& one_frame) {
  SCOPED_TRACE(name);
  const std::string path = dir.file(name);
  const rlim_t limit = one_frame.size() + one_frame.size() / 2;
  const ChildResult child = in_child_with_file_limit(limit, [&] {
    System<2> s = p.system;
    Writer writer(1, path, kColumns);
    try {
      for (int k = 0; k < 3; ++k, ++s.step) writer.observe(s, p.info());
    } catch (...) {
      writer.finish(s);  // as a caller that completes files after an error would
      throw;
    }
  });
  ASSERT_EQ(child.status, 0) << child.message;
  EXPECT_NE(child.message.find(name), std::string::npos) << child.message;
  EXPECT_FALSE(fs::exists(path)) << "a half-written file is under its final name";
  ASSERT_TRUE(fs::exists(path + ".part"));
  // The frame that hit the limit is cut off again (io/part_file.hpp): what is left is whole
  // frames, shorter than the limit, starting with the first.
  EXPECT_LT(fs::file_size(path + ".part"), limit);
  EXPECT_EQ(read_text(path + ".part").substr(0, one_frame.size()), one_frame);
}

TEST(TrajectoryFailure, FileSizeLimitMidFrameLeavesOnlyThePartFile) {
  TempDir dir;
  const Prepared p = prepared_system();
  const std::vector<Q> extxyz_columns = with_required({Q::kSpecies, Q::kPosition}, kColumns);
  const std::vector<Q> dump_columns = with_required({Q::kId, Q::kSpecies, Q::kPosition}, kColumns);
  const std::string dump_frame =
      format_lammps_dump_frame(gather_frame(p.system, p.info(), dump_columns));
  expect_limit_leaves_part_file<LammpsDumpTrajectory<2>>(p, dir, "trajectory.dump", dump_frame);

  write_extxyz(dir.file("one.extxyz"),
               to_xyz_frame(gather_frame(p.system, p.info(), extxyz_columns)));
  expect_limit_leaves_part_file<ExtxyzTrajectory<2>>(p, dir, "trajectory.extxyz",
                                                     read_text(dir.file("one.extxyz")));
}

TEST(TrajectoryFailure, FileSizeLimitOnAVtuFrameLeavesNoFrameAndAnEmptySeries) {
  ASSERT_TRUE(python_module("vtk", "python3-vtk9"));
  TempDir dir;
  const Prepared p = prepared_system();
  const std::string frame =
      format_vtu(gather_frame(p.system, p.info(), with_required({Q::kPosition}, kColumns)));
  const ChildResult child = in_child_with_file_limit(frame.size() / 2, [&] {
    VtuTrajectory<2> writer(1, dir.file("t.pvd"), dir.file("t"), "t", kColumns);
    try {
      writer.observe(p.system, p.info());
    } catch (...) {
      writer.finish(p.system);
      throw;
    }
  });
  ASSERT_EQ(child.status, 0) << child.message;
  EXPECT_NE(child.message.find(vtu_frame_name(p.system.step)), std::string::npos) << child.message;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.file("t"))) left.push_back(e.path().string());
  EXPECT_TRUE(left.empty()) << left.front();
  const Command c = run_script("traj_vtk_read.py", fmt::format("--pvd '{}'", dir.file("t.pvd")));
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_EQ(parse_reader_output(c.output, {}).header.at("datasets"), std::vector<std::string>{"0"});
}

// An HDF5 file is only whole once closed: a file-size limit hit at any frame leaves only
// `trajectory.h5.part`, and the error names the file.
TEST(TrajectoryFailure, FileSizeLimitOnH5mdLeavesOnlyThePartFile) {
  TempDir dir;
  const Prepared p = prepared_system();
  const std::string path = dir.file("trajectory.h5");
  const ChildResult child = in_child_with_file_limit(64 * 1024, [&] {
    System<2> s = p.system;
    H5mdTrajectory<2> writer(1, path, kColumns, 0);
    try {
      for (int k = 0; k < 1000; ++k, ++s.step) writer.observe(s, p.info());
    } catch (...) {
      writer.finish(s);
      throw;
    }
  });
  ASSERT_EQ(child.status, 0) << child.message;
  EXPECT_NE(child.message.find("trajectory.h5 (kept as"), std::string::npos) << child.message;
  EXPECT_FALSE(fs::exists(path)) << "a half-written file is under its final name";
  EXPECT_TRUE(fs::exists(path + ".part"));
  EXPECT_LE(fs::file_size(path + ".part"), 64u * 1024u);
}

TEST(TrajectoryFailure, FullDiskOnAnH5mdFrameStopsEveryLaterFrame) {
  TempDir dir;
  const Prepared p = prepared_system();
  const std::string path = dir.file("t.h5");
  fs::create_symlink("/dev/full", path + ".part");
  try {
    H5mdTrajectory<2> writer(1, path, kColumns, 0);
    expect_run_error_naming([&] { writer.observe(p.system, p.info()); }, "t.h5");
    expect_run_error_naming([&] { writer.observe(p.system, p.info()); }, "t.h5");
    writer.finish(p.system);
  } catch (const RunError& e) {
    // HDF5 may already fail to write the header to /dev/full: the same error, at creation.
    EXPECT_NE(std::string(e.what()).find("t.h5"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(TrajectoryFailure, FullDiskOnALammpsDataFrameLeavesNoFrame) {
  TempDir dir;
  const Prepared p = prepared_system();
  const std::string folder = dir.file("lammps");
  fs::create_directories(folder);
  const std::string frame = folder + "/" + lammps_data_frame_name(p.system.step);
  fs::create_symlink("/dev/full", frame + ".tmp");
  LammpsDataTrajectory<2> writer(1, folder, false, kColumns);
  expect_run_error_naming([&] { writer.observe(p.system, p.info()); },
                          lammps_data_frame_name(p.system.step));
  EXPECT_FALSE(fs::exists(frame));
  EXPECT_FALSE(fs::is_symlink(frame + ".tmp")) << "the temporary file must be removed";
}

}  // namespace
}  // namespace macromd
