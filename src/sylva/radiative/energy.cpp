#include <sylva/radiative/energy.hpp>

namespace sylva {

double EnergyBudget::closure(std::size_t b) const {
  double out = reflected[b] + lost[b] + unconverged[b];
  for (const auto& a : absorbed) out += a[b];
  return incident[b] - out;
}

}  // namespace sylva
