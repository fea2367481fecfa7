#include "macromd/force/make_pair_force.hpp"

#include <set>
#include <string>
#include <string_view>

#include "macromd/force/pair_force.hpp"
#include "macromd/force/potentials.hpp"

namespace macromd {
namespace {

// The name of the form potential `name` is evaluated with ("" for none).
std::string_view form_of(std::string_view name) {
  std::string_view form;
  Potentials::for_each([&]<class P>() {
    if (P::kName == name && P::kName != NoInteraction::kName) form = EvaluatorOf<P>::type::kName;
  });
  return form;
}

template <int D, class Form>
std::unique_ptr<ForceTerm<D>> single_form(const PairTable& table) {
  const int n = table.size();
  std::vector<typename Form::Pair> params;
  params.reserve(static_cast<std::size_t>(n) * n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const PairParams& p = table(a, b);
      params.push_back(form_of(p.potential).empty() ? typename Form::Pair{} : Form::prepare(p));
    }
  return std::make_unique<PairForce<D, Form>>(n, std::move(params));
}

}  // namespace

template <int D>
std::unique_ptr<ForceTerm<D>> make_pair_force(const PairTable& table) {
  std::set<std::string_view> forms;
  for (int a = 0; a < table.size(); ++a)
    for (int b = 0; b < table.size(); ++b) {
      const std::string_view form = form_of(table(a, b).potential);
      if (!form.empty()) forms.insert(form);
    }
  if (forms.empty()) return nullptr;
  if (forms.size() > 1) return std::make_unique<PairForce<D, Potentials::Mixed>>(table);
  std::unique_ptr<ForceTerm<D>> term;
  Potentials::for_each([&]<class P>() {
    if constexpr (std::is_same_v<typename EvaluatorOf<P>::type, P>)
      if (!term && P::kName == *forms.begin()) term = single_form<D, P>(table);
  });
  return term;
}

template std::unique_ptr<ForceTerm<2>> make_pair_force<2>(const PairTable&);
template std::unique_ptr<ForceTerm<3>> make_pair_force<3>(const PairTable&);

}  // namespace macromd
