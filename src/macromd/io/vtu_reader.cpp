#include "macromd/io/vtu_reader.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The key="value" attributes of the tag that starts at `at` (just after its name).
std::map<std::string, std::string> attributes(const std::string& text, std::size_t at,
                                              std::size_t end) {
  std::map<std::string, std::string> out;
  while (true) {
    const auto eq = text.find("=\"", at);
    if (eq == std::string::npos || eq >= end) return out;
    auto key_start = text.rfind(' ', eq);
    const std::string key = text.substr(key_start + 1, eq - key_start - 1);
    const auto close = text.find('"', eq + 2);
    if (close == std::string::npos || close > end) return out;
    out[key] = text.substr(eq + 2, close - eq - 2);
    at = close + 1;
  }
}

template <typename T>
void append_values(const char* data, std::size_t bytes, std::vector<double>& out) {
  for (std::size_t k = 0; k + sizeof(T) <= bytes; k += sizeof(T)) {
    T value;
    std::memcpy(&value, data + k, sizeof(T));
    out.push_back(static_cast<double>(value));
  }
}

}  // namespace

const VtuArray* VtuFrame::find_field(const std::string& name) const {
  for (const VtuArray& a : field)
    if (a.name == name) return &a;
  return nullptr;
}

const VtuArray* VtuFrame::find_point(const std::string& name) const {
  for (const VtuArray& a : point)
    if (a.name == name) return &a;
  return nullptr;
}

std::vector<std::string> read_pvd(const std::string& path) {
  const std::string text = slurp(path);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::string> files;
  for (auto at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const auto end = text.find('>', at);
    const auto attrs = attributes(text, at, end);
    const auto it = attrs.find("file");
    if (it != attrs.end()) files.push_back((folder / it->second).string());
  }
  if (files.empty()) throw InputError(fmt::format("{}: the collection lists no frames", path));
  return files;
}

VtuFrame read_vtu(const std::string& path) {
  const std::string text = slurp(path);
  const auto appended = text.find("<AppendedData encoding=\"raw\">");
  const auto marker = appended == std::string::npos ? appended : text.find('_', appended);
  if (marker == std::string::npos)
    throw InputError(fmt::format("{}: no raw appended data (not a VTU file macromd wrote)", path));
  if (text.find("header_type=\"UInt64\"") == std::string::npos)
    throw InputError(fmt::format("{}: expected header_type=\"UInt64\"", path));
  const std::size_t base = marker + 1;
  VtuFrame frame;
  const auto piece = text.find("<Piece");
  if (piece == std::string::npos) throw InputError(fmt::format("{}: no <Piece>", path));
  const auto piece_attrs = attributes(text, piece, text.find('>', piece));
  frame.n = piece_attrs.count("NumberOfPoints") ? std::stoul(piece_attrs.at("NumberOfPoints")) : 0;
  const auto section_of = [&](std::size_t at) -> std::string {
    for (const char* s : {"FieldData", "PointData", "Points", "Cells", "CellData"}) {
      const auto open = text.rfind(fmt::format("<{}>", s), at);
      const auto close = text.rfind(fmt::format("</{}>", s), at);
      if (open != std::string::npos && (close == std::string::npos || close < open)) return s;
    }
    return "";
  };
  for (auto at = text.find("<DataArray"); at != std::string::npos && at < appended;
       at = text.find("<DataArray", at + 1)) {
    const std::string section = section_of(at);
    if (section != "FieldData" && section != "PointData" && section != "Points") continue;
    const auto attrs = attributes(text, at, text.find('>', at));
    VtuArray array;
    array.name = attrs.count("Name") ? attrs.at("Name") : "";
    array.type = attrs.count("type") ? attrs.at("type") : "";
    array.components =
        attrs.count("NumberOfComponents") ? std::stoi(attrs.at("NumberOfComponents")) : 1;
    if (!attrs.count("format") || attrs.at("format") != "appended" || !attrs.count("offset"))
      throw InputError(
          fmt::format("{}: array '{}' is not in the appended format", path, array.name));
    const std::size_t offset = base + std::stoull(attrs.at("offset"));
    std::uint64_t bytes = 0;
    if (offset + sizeof bytes > text.size())
      throw InputError(
          fmt::format("{}: array '{}' lies beyond the end of the data", path, array.name));
    std::memcpy(&bytes, text.data() + offset, sizeof bytes);
    if (offset + sizeof bytes + bytes > text.size())
      throw InputError(fmt::format("{}: array '{}' is cut short", path, array.name));
    const char* data = text.data() + offset + sizeof bytes;
    if (array.type == "Float64")
      append_values<double>(data, bytes, array.values);
    else if (array.type == "Float32")
      append_values<float>(data, bytes, array.values);
    else if (array.type == "Int64")
      append_values<std::int64_t>(data, bytes, array.values);
    else if (array.type == "Int32")
      append_values<std::int32_t>(data, bytes, array.values);
    else if (array.type == "UInt8")
      append_values<std::uint8_t>(data, bytes, array.values);
    else
      throw InputError(
          fmt::format("{}: array '{}' has unknown type '{}'", path, array.name, array.type));
    if (section == "Points") {
      frame.points = std::move(array.values);
    } else {
      (section == "FieldData" ? frame.field : frame.point).push_back(std::move(array));
    }
  }
  if (frame.points.size() != 3 * frame.n)
    throw InputError(
        fmt::format("{}: {} point coordinates for {} points", path, frame.points.size(), frame.n));
  for (const VtuArray& a : frame.point)
    if (a.values.size() != frame.n * static_cast<std::size_t>(a.components))
      throw InputError(fmt::format("{}: point array '{}' has {} values for {} points", path, a.name,
                                   a.values.size(), frame.n));
  return frame;
}

}  // namespace macromd
