#pragma once
// The sweep's grid and its fixed warm-start tree.
//
// Points are numbered inclination-major: p = i_incl · n_alt + i_alt. The
// warm start of a point comes from ONE fixed neighbour, decided by the
// grid alone (never by which point happens to be done first):
//   - the previous altitude at the same inclination, (i_alt − 1, i_incl);
//   - the first altitude takes the first altitude of the previous
//     inclination, (0, i_incl − 1);
//   - point 0 is the root (cold start).
// So the tree is a spine along the inclinations at the first altitude with
// one chain along the altitudes hanging from each spine point; a parent's
// number is always below its child's, so the numbering is a topological
// order (a one-process sweep just runs the points in order).
#include <string>
#include <vector>

namespace vls_sweep {

struct Grid {
  std::vector<double> altitudes_km;
  std::vector<double> inclinations_deg;
  int num_altitudes() const { return static_cast<int>(altitudes_km.size()); }
  int num_inclinations() const { return static_cast<int>(inclinations_deg.size()); }
  int size() const { return num_altitudes() * num_inclinations(); }
  int altitude_index(int p) const { return p % num_altitudes(); }
  int inclination_index(int p) const { return p / num_altitudes(); }
  double altitude_km(int p) const { return altitudes_km[altitude_index(p)]; }
  double inclination_deg(int p) const { return inclinations_deg[inclination_index(p)]; }
  // The fixed warm-start neighbour of point p; −1 for the root.
  int parent(int p) const;
  // The points whose parent is p, in increasing order.
  std::vector<int> children(int p) const;
};

// "a:b:n" (n values from a to b, evenly spaced, n ≥ 1; n = 1 gives a) or
// "x,y,z" (the values as given). Values must be increasing. Throws
// std::invalid_argument naming `what` and what is wrong.
std::vector<double> parse_axis(const std::string& spec, const std::string& what);

}  // namespace vls_sweep
