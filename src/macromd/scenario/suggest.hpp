#pragma once
// "Did you mean ...?" for misspelt keys and names: the closest candidate by edit distance
// (Damerau-Levenshtein, optimal string alignment, case-insensitive), when it is close enough
// to be a plausible typo.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace macromd {

// Insertions, deletions, substitutions and swaps of two adjacent letters turning `a` into `b`,
// ignoring case.
[[nodiscard]] int edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, if within 1 edit (words of up to 5 letters), 2 (up to 8) or 3.
[[nodiscard]] std::optional<std::string> closest_match(std::string_view word,
                                                       std::span<const std::string> candidates);

// "did you mean 'x'?" when a candidate is close, else "<known_label>: a, b, c" (or "" when
// there are no candidates or no label).
[[nodiscard]] std::string suggestion_hint(std::string_view word,
                                          std::span<const std::string> candidates,
                                          std::string_view known_label);

// "a, b, c".
[[nodiscard]] std::string join(std::span<const std::string> words,
                               std::string_view separator = ", ");

}  // namespace macromd
