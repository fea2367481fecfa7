// Reading back macromd's VTU frames (for `macromd render`): every value the writer wrote comes
// back bit for bit, per particle in id order; a damaged file is an InputError naming it.
#include "macromd/io/vtu_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/trajectory_test_support.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/vtu_writer.hpp"

namespace macromd::trajectory_test {
namespace {

using Q = TrajectoryQuantity;
const std::vector<Q> kAllColumns = {
    Q::kId,    Q::kSpecies,       Q::kGroup,           Q::kPosition, Q::kVelocity,
    Q::kForce, Q::kKineticEnergy, Q::kPotentialEnergy, Q::kSpeed,    Q::kVirial};

TEST(VtuReader, ReadsBackEveryFrameTheWriterWrote) {
  TempDir dir;
  std::vector<std::unique_ptr<Observer<2>>> writers;
  writers.push_back(std::make_unique<VtuTrajectory<2>>(
      10, dir.file("trajectory.pvd"), dir.file("trajectory"), "trajectory", kAllColumns));
  const RunResult<2> run = run_with(small_system_2d(), std::move(writers), 10, 40);
  const std::vector<std::string> files = read_pvd(dir.file("trajectory.pvd"));
  ASSERT_EQ(files.size(), run.snapshots.size());
  for (std::size_t k = 0; k < files.size(); ++k) {
    const Snapshot<2>& s = run.snapshots[k];
    const VtuFrame f = read_vtu(files[k]);
    ASSERT_EQ(f.n, s.particles.size());
    EXPECT_EQ(f.find_field("step")->values.at(0), static_cast<double>(s.step));
    EXPECT_EQ(f.find_field("TimeValue")->values.at(0), s.time);
    const VtuArray* id = f.find_point("id");
    const VtuArray* species = f.find_point("species");
    const VtuArray* velocity = f.find_point("velocity");
    const VtuArray* pe = f.find_point("potential_energy");
    ASSERT_TRUE(id && species && velocity && pe);
    EXPECT_EQ(velocity->components, 3);
    for (std::size_t i = 0; i < f.n; ++i) {
      const ParticleRecord<2>& p = s.particles.at(static_cast<std::int64_t>(id->values[i]));
      EXPECT_EQ(f.points[3 * i], p.x[0]);
      EXPECT_EQ(f.points[3 * i + 1], p.x[1]);
      EXPECT_EQ(f.points[3 * i + 2], 0.0);
      EXPECT_EQ(species->values[i], p.species);
      EXPECT_EQ(velocity->values[3 * i + 1], p.v[1]);
      EXPECT_EQ(pe->values[i], p.pe);
    }
  }
}

TEST(VtuReader, DamagedFilesAreInputErrors) {
  TempDir dir;
  std::vector<std::unique_ptr<Observer<2>>> writers;
  writers.push_back(std::make_unique<VtuTrajectory<2>>(
      10, dir.file("trajectory.pvd"), dir.file("trajectory"), "trajectory", kAllColumns));
  (void)run_with(small_system_2d(), std::move(writers), 10, 10);
  const std::string file = read_pvd(dir.file("trajectory.pvd")).front();
  const std::string text = read_text(file);
  const auto expect_error = [&](const std::string& damaged, const std::string& message) {
    std::ofstream(dir.file("bad.vtu"), std::ios::binary | std::ios::trunc) << damaged;
    try {
      (void)read_vtu(dir.file("bad.vtu"));
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(e.formatted().find("bad.vtu"), std::string::npos) << e.formatted();
      EXPECT_NE(e.formatted().find(message), std::string::npos) << e.formatted();
    }
  };
  // 40 bytes of data: TimeValue and step (16 bytes each with their headers) fit, box_lo not.
  expect_error(text.substr(0, text.find('_', text.find("<AppendedData")) + 1 + 40),
               "array 'box_lo' is cut short");
  expect_error(text.substr(0, text.find("<AppendedData")), "no raw appended data");
  std::ofstream(dir.file("empty.pvd")) << "<VTKFile><Collection></Collection></VTKFile>\n";
  EXPECT_THROW((void)read_pvd(dir.file("empty.pvd")), InputError);
  EXPECT_THROW((void)read_vtu(dir.file("missing.vtu")), InputError);
}

}  // namespace
}  // namespace macromd::trajectory_test
