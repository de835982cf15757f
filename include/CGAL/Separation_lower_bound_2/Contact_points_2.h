// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_CONTACT_POINTS_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_CONTACT_POINTS_2_H

#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
Local shape of A at a contact point, which decides how the point's normals
combine (\ref secSLBContacts):
- `edge`: one normal n; a motion is feasible iff it does not push the point into A, to first order;
- `convex`: a convex vertex of A with normals n1, n2; feasible iff feasible for n1 **or** n2;
- `concave`: a reflex vertex of A with normals n1, n2; feasible iff feasible for n1 **and** n2.
*/
enum class Contact_kind { edge, convex, concave };

/*!
\ingroup PkgSeparationLowerBound2Ref
How a convex vertex of A at which B lies along both edges is modelled.
- `strong` (default): two edge points at the vertex, one per edge normal, each to be covered.
  Valid because the points of B just beside the vertex on each edge must be freed too, and
  feasibility regions are closed.
- `paper`: one convex point with the *or* constraint of both normals (the paper's model;
  weaker, so its bounds are never larger).
- `split`: the paper's Algorithm 2, line 2: every convex and concave vertex point becomes
  two edge points at the vertex, one per incident edge. For convex vertices this is `strong`;
  a concave point's *and* becomes two points that may be freed by different pieces (weaker,
  so its bounds are never larger than `strong`'s).

Convex vertices touched by B at an isolated point keep the *or* constraint in every model
(splitting them would demand both normals and could overstate the bound).
*/
enum class Vertex_model { strong, paper, split };

/// `"edge"`, `"convex"` or `"concave"`.
inline const char* to_string(Contact_kind k)
{
  switch(k) {
    case Contact_kind::edge: return "edge";
    case Contact_kind::convex: return "convex";
    default: return "concave";
  }
}

/// `"strong"`, `"paper"` or `"split"`.
inline const char* to_string(Vertex_model m)
{
  switch(m) {
    case Vertex_model::strong: return "strong";
    case Vertex_model::paper: return "paper";
    default: return "split";
  }
}

/*!
\ingroup PkgSeparationLowerBound2Ref
A sampled point of ∂A ∩ ∂B with its constraint: the
data the lower-bound arrangements consume. Normals are the exact, unnormalised
outward normals of A's edges, n = (b.y - a.y, a.x - b.x) for the edge a->b of
the counter-clockwise A.
*/
template <class K>
struct Contact_point_2
{
  std::size_t id;                          ///< 0, 1, 2, ... in order along the boundary of A
  typename K::Point_2 point;               ///< exact position
  Contact_kind kind;                       ///< how `normals` combine
  std::vector<typename K::Vector_2> normals; ///< one normal (edge) or two (convex, concave; previous edge first)
  std::size_t edge;                        ///< the edge of A whose normal is `normals.back()`
  std::optional<std::size_t> vertex;       ///< the vertex of A at the point, if any
};

/// The outward normal of edge `i` of the counter-clockwise polygon `a`.
template <class K>
typename K::Vector_2 outward_normal(const CGAL::Polygon_2<K>& a, std::size_t i)
{
  const typename K::Point_2& p = a.vertex(static_cast<int>(i));
  const typename K::Point_2& q = a.vertex(static_cast<int>((i + 1) % a.size()));
  return typename K::Vector_2(q.y() - p.y(), p.x() - q.x());
}

/*!
\ingroup PkgSeparationLowerBound2Ref

Samples `points_per_segment` = K >= 2 points on every contact segment (both ends
and K - 2 evenly spaced interior points; the paper uses K = 3), adds every
isolated contact point, and classifies each (\ref secSLBContacts). A vertex of A is one
sample even when it ends two contact segments; it is a convex or concave point
only when B lies along both of its edges, otherwise an edge point of the edge
in contact. A vertex between collinear edges is an edge point.

\throws Invalid_input if `points_per_segment < 2`.
*/
template <class K>
std::vector<Contact_point_2<K>>
sample_contact_points(const Interlocked_pair_2<K>& pair, std::size_t points_per_segment, Vertex_model model)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  typedef typename K::Vector_2 Vector_2;
  if(points_per_segment < 2)
    throw Invalid_input("points per contact segment must be at least 2 (both ends), got " + std::to_string(points_per_segment));
  const CGAL::Polygon_2<K>& a = pair.atomic();
  const std::size_t n = a.size();
  const auto& segments = pair.contacts().segments;
  std::vector<bool> starts_at_vertex(n, false), ends_at_vertex(n, false); // per edge: t0 == 0, t1 == 1
  for(const auto& s : segments) {
    if(s.t0 == FT(0)) starts_at_vertex[s.edge] = true;
    if(s.t1 == FT(1)) ends_at_vertex[s.edge] = true;
  }
  std::vector<Contact_point_2<K>> out;
  auto add = [&](const Point_2& p, Contact_kind k, std::vector<Vector_2> normals, std::size_t edge,
                 std::optional<std::size_t> vertex) {
    out.push_back(Contact_point_2<K>{out.size(), p, k, std::move(normals), edge, vertex});
  };
  // a vertex v where B lies on both sides (both_sides) or at an isolated point
  auto add_vertex = [&](std::size_t v, bool both_sides) {
    const std::size_t prev = (v + n - 1) % n;
    const Vector_2 np = outward_normal(a, prev), nv = outward_normal(a, v);
    auto add_split = [&]() {
      add(a.vertex(static_cast<int>(v)), Contact_kind::edge, {np}, prev, v);
      add(a.vertex(static_cast<int>(v)), Contact_kind::edge, {nv}, v, v);
    };
    switch(CGAL::orientation(a.vertex(static_cast<int>(prev)), a.vertex(static_cast<int>(v)),
                             a.vertex(static_cast<int>((v + 1) % n)))) {
      case CGAL::LEFT_TURN:
        if(both_sides && model != Vertex_model::paper) add_split();
        else add(a.vertex(static_cast<int>(v)), Contact_kind::convex, {np, nv}, v, v);
        break;
      case CGAL::RIGHT_TURN:
        if(model == Vertex_model::split) add_split();
        else add(a.vertex(static_cast<int>(v)), Contact_kind::concave, {np, nv}, v, v);
        break;
      default:
        add(a.vertex(static_cast<int>(v)), Contact_kind::edge, {nv}, v, v);
    }
  };
  for(const auto& s : segments) {
    const std::size_t i = s.edge, next = (i + 1) % n, prev = (i + n - 1) % n;
    const Vector_2 ni = outward_normal(a, i);
    if(s.t0 == FT(0)) {
      if(ends_at_vertex[prev]) add_vertex(i, true);
      else add(s.segment.source(), Contact_kind::edge, {ni}, i, i);
    } else {
      add(s.segment.source(), Contact_kind::edge, {ni}, i, std::nullopt);
    }
    const Vector_2 d = s.segment.target() - s.segment.source();
    for(std::size_t j = 1; j + 1 < points_per_segment; ++j)
      add(s.segment.source() + d * (FT(static_cast<int>(j)) / FT(static_cast<int>(points_per_segment - 1))),
          Contact_kind::edge, {ni}, i, std::nullopt);
    if(s.t1 == FT(1)) {
      if(!starts_at_vertex[next]) add(s.segment.target(), Contact_kind::edge, {ni}, i, next);
    } else {
      add(s.segment.target(), Contact_kind::edge, {ni}, i, std::nullopt);
    }
  }
  for(const auto& c : pair.contacts().points) {
    if(c.vertex) add_vertex(*c.vertex, false);
    else add(c.point, Contact_kind::edge, {outward_normal(a, c.edge)}, c.edge, std::nullopt);
  }
  return out;
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_CONTACT_POINTS_2_H
