#include "macromd/app/field_outputs.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "macromd/analysis/field_averager.hpp"
#include "macromd/analysis/line_profile.hpp"
#include "macromd/analysis/probe_series.hpp"
#include "macromd/app/field_settings.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/field_files.hpp"
#include "macromd/io/profile_csv.hpp"
#include "macromd/render/field_map.hpp"

namespace macromd {

namespace fs = std::filesystem;

void validate_field_outputs(const Scenario& scenario) {
  std::set<std::string> fields, profiles, probes;
  const auto unique = [](std::set<std::string>& names, const std::string& name,
                         const OutputSpec& spec, std::string_view kind) {
    if (!names.insert(name).second)
      throw InputError(
          fmt::format("two {} outputs are named '{}' and would write the same files", kind, name),
          spec.origin.of("name"), "give each its own name = \"...\"");
  };
  for (const auto& spec : scenario.output.fields)
    unique(fields, read_field_settings(spec, scenario).name, spec, "field");
  for (const auto& spec : scenario.output.profiles)
    unique(profiles, read_profile_settings(spec, scenario).name, spec, "profile");
  for (const auto& spec : scenario.output.probes)
    unique(probes, read_probe_settings(spec, scenario).name, spec, "probe");
}

template <int D>
std::vector<std::unique_ptr<Observer<D>>> make_field_outputs(const Scenario& scenario,
                                                             const std::string& run_dir) {
  std::vector<std::unique_ptr<Observer<D>>> out;
  for (const auto& spec : scenario.output.fields) {
    const FieldOutputSettings s = read_field_settings(spec, scenario);
    std::vector<std::unique_ptr<FieldSink>> sinks;
    sinks.push_back(std::make_unique<FieldFiles>(run_dir, s.name));
    if (!s.maps.images.empty())
      sinks.push_back(std::make_unique<FieldMaps>((fs::path(run_dir) / "fields" / s.name).string(),
                                                  s.maps, scenario.simulation.name));
    out.push_back(std::make_unique<FieldAverager<D>>(s.averager, std::move(sinks)));
  }
  for (const auto& spec : scenario.output.profiles) {
    const ProfileSettings s = read_profile_settings(spec, scenario);
    auto files = std::make_shared<ProfileFiles>((fs::path(run_dir) / "profiles" / s.name).string(),
                                                ProfileMeta{s.start, s.end, s.bins, s.width});
    out.push_back(std::make_unique<LineProfile<D>>(
        WindowClock{s.every, s.samples}, s.min_samples, s.start, s.end, s.bins, s.width, s.fields,
        [files](const ProfileWindow& w) { files->write(w); }));
  }
  for (const auto& spec : scenario.output.probes) {
    const ProbeSettings s = read_probe_settings(spec, scenario);
    auto file =
        std::make_shared<ProbeFile>((fs::path(run_dir) / "probes" / (s.name + ".csv")).string(), D,
                                    s.radius, s.min_samples, s.points);
    out.push_back(std::make_unique<ProbeSeries<D>>(
        WindowClock{s.every, s.samples}, s.min_samples, s.points, s.radius, s.fields,
        [file](const ProbeWindow& w) { file->write(w); }, [file] { file->complete(); }));
  }
  return out;
}

template std::vector<std::unique_ptr<Observer<2>>> make_field_outputs<2>(const Scenario&,
                                                                         const std::string&);
template std::vector<std::unique_ptr<Observer<3>>> make_field_outputs<3>(const Scenario&,
                                                                         const std::string&);

}  // namespace macromd
