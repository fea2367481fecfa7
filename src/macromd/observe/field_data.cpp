#include "macromd/observe/field_data.hpp"

#include <algorithm>
#include <stdexcept>

namespace macromd {
namespace {

const std::vector<std::string> kNonFields = {"x", "y", "z", "samples", "valid"};

}  // namespace

std::size_t FieldData::cell_count() const {
  std::size_t n = 1;
  for (const int c : cells) n *= static_cast<std::size_t>(c);
  return n;
}

int FieldData::column_index(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

const std::vector<double>& FieldData::column(const std::string& name) const {
  const int k = column_index(name);
  if (k < 0) throw std::out_of_range("field grid has no column " + name);
  return values[static_cast<std::size_t>(k)];
}

bool FieldData::valid(std::size_t k) const {
  const int v = column_index("valid");
  return v < 0 || values[static_cast<std::size_t>(v)][k] != 0.0;
}

std::vector<std::string> FieldData::field_names() const {
  std::vector<std::string> out;
  for (const std::string& c : columns)
    if (std::find(kNonFields.begin(), kNonFields.end(), c) == kNonFields.end()) out.push_back(c);
  return out;
}

}  // namespace macromd
