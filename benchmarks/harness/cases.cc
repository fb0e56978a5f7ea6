#include "cases.h"

namespace bench {

std::vector<Case> all_cases(const std::vector<int>& threads, bool quick) {
  std::vector<Case> cases;
  auto append = [&cases](std::vector<Case> more) {
    for (Case& c : more) cases.push_back(std::move(c));
  };
  append(orbit_cases(threads, quick));
  if (!quick) append(scipy_cases());
  append(lq_cases(quick));
  append(staging_cases(quick));
  if (!quick) append(vls_cases(threads));
  return cases;
}

}  // namespace bench
