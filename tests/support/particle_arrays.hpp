// Particle arrays in cell order for tests that call the force loop directly.
#pragma once
#include <vector>

#include "backends/cpu/forces.hpp"

namespace shoal::testing {

struct ParticleArrays {
  std::vector<Vec3d> pos;
  std::vector<Vec3f> vel, ace;
  std::vector<real> rho, press, drho, inv_rho, psi, dpsi;
  std::vector<std::uint8_t> type;
  std::vector<ShiftAccum> shift;
  CellList cells;

  // Sorts `unsorted` (with its types) by cell into pos/type and sizes every other array.
  void place(const std::vector<Vec3d>& unsorted, const std::vector<std::uint8_t>& types) {
    std::vector<std::uint32_t> order;
    cells.build(unsorted, order);
    pos.clear();
    type.clear();
    for (auto i : order) { pos.push_back(unsorted[i]); type.push_back(types[i]); }
    const std::size_t n = pos.size();
    vel.assign(n, Vec3f()); ace.assign(n, Vec3f()); rho.assign(n, 1000); press.assign(n, 0); drho.assign(n, 0);
    shift.assign(n, ShiftAccum{});
    psi.assign(n, 0); dpsi.assign(n, 0);
  }
  InteractionInput in() {
    inv_rho.resize(rho.size());
    for (std::size_t i = 0; i < rho.size(); ++i) inv_rho[i] = real(1) / rho[i];
    return {std::uint32_t(pos.size()), pos.data(), vel.data(), rho.data(), press.data(), inv_rho.data(), type.data(),
            psi.data()};
  }
  InteractionOutput out() { return {ace.data(), drho.data(), shift.data(), dpsi.data()}; }
};

}  // namespace shoal::testing
