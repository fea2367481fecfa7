#include "macromd/io/h5md_trajectory.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <system_error>

#include "macromd/core/error.hpp"
#include "macromd/io/h5md_file.hpp"
#include "macromd/io/output_start.hpp"
#include "macromd/version.hpp"

namespace macromd {
namespace {

using Type = H5mdFile::Type;
constexpr char kParticles[] = "particles/all";

// The H5MD element of a column: its scenario name (H5MD's own position, velocity, force, id and
// species are spelled the same).
[[nodiscard]] std::string element_name(TrajectoryQuantity q) { return std::string(column_name(q)); }

// Species and groups never change for a particle: time-independent elements.
[[nodiscard]] bool time_independent(TrajectoryQuantity q) {
  return q == TrajectoryQuantity::kSpecies || q == TrajectoryQuantity::kGroup;
}

}  // namespace

template <int D>
H5mdTrajectory<D>::H5mdTrajectory(std::int64_t interval, std::string path,
                                  const std::vector<TrajectoryQuantity>& columns, int compression)
    : Observer<D>(interval),
      quantities_(with_required(
          {TrajectoryQuantity::kId, TrajectoryQuantity::kSpecies, TrajectoryQuantity::kPosition},
          columns)),
      needs_state_(macromd::needs_state(quantities_)),
      path_(std::move(path)),
      compression_(compression) {
  const std::string prefix = fmt::format("cannot write {} (kept as {})", path_, part_path());
  if (output_start() == OutputStart::kContinue) {
    // A resumed run: the file of the interrupted one goes on (read_state cuts it back). One the
    // run had completed after its checkpoint grows on under its .part name again.
    std::error_code ec;
    if (!std::filesystem::exists(part_path(), ec) && std::filesystem::exists(path_, ec))
      std::filesystem::rename(path_, part_path(), ec);
    if (std::filesystem::exists(part_path(), ec)) {
      file_ = std::make_unique<H5mdFile>(part_path(), prefix, H5mdFile::Existing{});
      return;
    }
  }
  file_ = std::make_unique<H5mdFile>(part_path(), prefix);
  // The header does not depend on the particles: a run that writes no frame still leaves a
  // file that says what it is.
  H5mdFile& f = *file_;
  f.group("h5md/author");
  f.group("h5md/creator");
  const std::int32_t version[] = {1, 1};
  f.attribute("h5md", "version", version);
  const char* user = std::getenv("USER");
  f.attribute("h5md/author", "name", std::string(user && *user ? user : "unknown"));
  f.attribute("h5md/creator", "name", std::string("macromd"));
  f.attribute("h5md/creator", "version", std::string(kVersion));
}

template <int D>
H5mdTrajectory<D>::~H5mdTrajectory() = default;

template <int D>
void H5mdTrajectory<D>::first_frame(const TrajectoryFrame<D>& frame) {
  H5mdFile& f = *file_;
  const std::string particles = kParticles;
  f.group(particles + "/box");
  const std::int32_t dimension[] = {D};
  f.attribute(particles + "/box", "dimension", dimension, true);
  std::vector<std::string> boundary;
  std::vector<double> lo;
  for (int d = 0; d < D; ++d) {
    boundary.push_back(frame.box.periodic(d) ? "periodic" : "none");
    lo.push_back(frame.box.lo[d]);
  }
  f.attribute(particles + "/box", "boundary", boundary);
  f.group("parameters/macromd");
  f.attribute("parameters/macromd", "box_lo", lo);
  f.attribute("parameters/macromd", "species_names", frame.species_names);
  if (!frame.group_names.empty())
    f.attribute("parameters/macromd", "group_names", frame.group_names);

  const std::uint64_t n = frame.n;
  slot_ids_ = frame.find(TrajectoryQuantity::kId)->integer;
  std::vector<double> mass(n);
  const ColumnValues* species = frame.find(TrajectoryQuantity::kSpecies);
  for (std::size_t i = 0; i < n; ++i)
    mass[i] = frame.species_masses[static_cast<std::size_t>(species->integer[i])];
  f.fixed(particles + "/mass", Type::kFloat64, n, mass.data());
  // The series are created in the order of the frame's columns, after the box's edges.
  (void)f.series(particles + "/box/edges", Type::kFloat64, {D, D}, 0);
  for (const ColumnValues& c : frame.columns) {
    const std::string path = particles + "/" + element_name(c.quantity);
    if (time_independent(c.quantity)) {
      std::vector<std::int32_t> values(c.integer.begin(), c.integer.end());
      f.fixed(path, Type::kInt32, n, values.data());
      continue;
    }
    std::vector<std::uint64_t> shape = {n};
    if (c.width > 1 || c.quantity == TrajectoryQuantity::kPosition)
      shape.push_back(static_cast<std::uint64_t>(c.width));
    (void)f.series(path, c.quantity == TrajectoryQuantity::kId ? Type::kInt64 : Type::kFloat64,
                   shape, compression_);
  }
}

template <int D>
void H5mdTrajectory<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  if (!file_)
    throw RunError(
        fmt::format("cannot write {}: an earlier write to {} failed", path_, part_path()));
  try {
    const TrajectoryFrame<D> frame = gather_frame(system, info, quantities_);
    if (frames_ == 0) first_frame(frame);

    // Each particle's slot: frames and slots are both in ascending id order.
    const std::vector<std::int64_t>& ids = frame.find(TrajectoryQuantity::kId)->integer;
    slot_of_.resize(frame.n);
    std::size_t slot = 0;
    for (std::size_t i = 0; i < frame.n; ++i) {
      while (slot < slot_ids_.size() && slot_ids_[slot] < ids[i]) ++slot;
      if (slot == slot_ids_.size() || slot_ids_[slot] != ids[i])
        throw RunError(fmt::format(
            "cannot write {}: particle {} was not in the first frame, and an H5MD file keeps "
            "the first frame's particles",
            path_, ids[i]));
      slot_of_[i] = slot;
    }
    const bool complete = frame.n == slot_ids_.size();
    const bool again = frames_ > 0 && frame.step == last_step_;

    const std::size_t n = slot_ids_.size();
    std::vector<double> edges(D * D, 0.0);  // the edge vectors as rows: a diagonal matrix
    for (int d = 0; d < D; ++d) edges[d * D + d] = frame.box.length(d);
    int series = 0;
    file_->append(series++, frame.step, frame.time, edges.data(), again);
    std::vector<double> reals;
    std::vector<std::int64_t> integers;
    for (const ColumnValues& c : frame.columns) {
      if (time_independent(c.quantity)) continue;
      const auto w = static_cast<std::size_t>(c.width);
      if (c.quantity == TrajectoryQuantity::kId) {
        const void* data = c.integer.data();
        if (!complete) {  // lost particles leave their slot at id -1
          integers.assign(n, -1);
          for (std::size_t i = 0; i < frame.n; ++i) integers[slot_of_[i]] = c.integer[i];
          data = integers.data();
        }
        file_->append(series++, frame.step, frame.time, data, again);
        continue;
      }
      const void* data = c.real.data();
      if (!complete) {  // and NaN in every real
        reals.assign(n * w, std::numeric_limits<double>::quiet_NaN());
        for (std::size_t i = 0; i < frame.n; ++i)
          for (std::size_t k = 0; k < w; ++k) reals[slot_of_[i] * w + k] = c.real[i * w + k];
        data = reals.data();
      }
      file_->append(series++, frame.step, frame.time, data, again);
    }
    file_->flush();
    if (!again) ++frames_;
    last_step_ = frame.step;
  } catch (const RunError&) {
    file_.reset();  // closes what can be closed; the file stays as .part
    throw;
  }
}

template <int D>
void H5mdTrajectory<D>::write_state(StateWriter& out) const {
  out.tag("h5md");
  out.put(frames_);
  out.put(last_step_);
  out.put_vector(slot_ids_);
}

template <int D>
void H5mdTrajectory<D>::read_state(StateReader& in, const System<D>& /*system*/) {
  in.expect("h5md");
  frames_ = in.get<std::int64_t>();
  last_step_ = in.get<std::int64_t>();
  slot_ids_ = in.get_vector<std::int64_t>();
  if (frames_ == 0 || !file_) return;
  // The series in the order first_frame() made them: the box's edges, then each column's.
  const auto frames = static_cast<std::uint64_t>(frames_);
  const std::uint64_t n = slot_ids_.size();
  const std::string particles = kParticles;
  (void)file_->reopen_series(particles + "/box/edges", H5mdFile::Type::kFloat64, {D, D}, frames);
  for (const TrajectoryQuantity q : quantities_) {
    if (time_independent(q)) continue;
    const int width = column_width<D>(q);
    std::vector<std::uint64_t> shape = {n};
    if (width > 1 || q == TrajectoryQuantity::kPosition)
      shape.push_back(static_cast<std::uint64_t>(width));
    (void)file_->reopen_series(
        particles + "/" + element_name(q),
        q == TrajectoryQuantity::kId ? H5mdFile::Type::kInt64 : H5mdFile::Type::kFloat64, shape,
        frames);
  }
  file_->flush();
}

template <int D>
void H5mdTrajectory<D>::finish(const System<D>&) {
  if (!file_) return;  // failed earlier: left as .part
  try {
    file_->close();
  } catch (const RunError&) {
    file_.reset();
    throw;
  }
  file_.reset();
  std::error_code ec;
  std::filesystem::rename(part_path(), path_, ec);
  if (ec)
    throw RunError(fmt::format("cannot rename {} to {}: {}", part_path(), path_, ec.message()));
}

template class H5mdTrajectory<2>;
template class H5mdTrajectory<3>;

}  // namespace macromd
