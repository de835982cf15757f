// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of package 2: the exact plan verifier on hand-made plans whose validity is evident from
// the geometry (each invalid one with the violation it must name), the plan JSON, the convex
// decomposition, the transit squares and grid, and the planner, whose plans the verifier judges.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2.h>
#include <CGAL/Separation_lower_bound_2.h>

#include <CGAL/convex_hull_2.h>

// the public headers define no macros for their users (plan_io.h asks Boost for its old bind
// placeholders for one include only)
#ifdef BOOST_BIND_GLOBAL_PLACEHOLDERS
#error "a public header of divsep left BOOST_BIND_GLOBAL_PLACEHOLDERS defined"
#endif

#include <catch2/catch.hpp>

#include "../support/plan_verdict.h"

#include "../support/lower_bound_support.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_2 Point;
typedef K::Vector_2 Vector;
namespace DP = CGAL::Disassembly_planning_2;
namespace SLB = CGAL::Separation_lower_bound_2;
typedef DP::Plan_2<K> Plan;

namespace {

CGAL::Polygon_2<K> rect(FT x0, FT y0, FT x1, FT y1)
{
  CGAL::Polygon_2<K> p;
  p.push_back(Point(x0, y0));
  p.push_back(Point(x1, y0));
  p.push_back(Point(x1, y1));
  p.push_back(Point(x0, y1));
  return p;
}

// A = [0, 4] x [0, 2] on a slab of ice B = [-1, 5] x [-3, 0]; box [-2, 6] x [-4, 4]
Plan slab(std::vector<std::vector<CGAL::Polygon_2<K>>> pieces, std::vector<std::pair<std::size_t, Vector>> moves)
{
  Plan p;
  p.atomic = rect(0, 0, 4, 2);
  p.divisible = CGAL::Polygon_with_holes_2<K>(rect(-1, -3, 5, 0));
  p.box = CGAL::Iso_rectangle_2<K>(Point(-2, -4), Point(6, 4));
  for(std::size_t i = 0; i < pieces.size(); ++i) p.pieces.push_back({i, pieces[i]});
  for(const auto& m : moves) p.moves.push_back({m.first, m.second});
  return p;
}

} // namespace

using divsep_test::problem;

TEST_CASE("verifier: valid plans", "[verify]")
{
  // one piece, straight down and out
  CHECK(problem(slab({{rect(-1, -3, 5, 0)}}, {{0, Vector(0, -5)}})) == "");
  // two pieces, one of them in two parts, leaving by different sides; a move along A's edge
  // (touching, not entering) is allowed
  CHECK(problem(slab({{rect(-1, -3, 2, 0)}, {rect(2, -3, 5, -1), rect(2, -1, 5, 0)}},
                     {{1, Vector(4, 0)}, {0, Vector(0, -2)}, {0, Vector(-4, 0)}})) == "");
  // the right piece first slides right along A's bottom edge, then goes up beyond the top side
  CHECK(problem(slab({{rect(-1, -3, 2, 0)}, {rect(2, -3, 5, 0)}}, {{1, Vector(2, 0)}, {1, Vector(0, 10)}, {0, Vector(-10, 0)}})) == "");
}

TEST_CASE("verifier: each violation named", "[verify]")
{
  // a move that clips A
  CHECK_THAT(problem(slab({{rect(-1, -3, 5, 0)}}, {{0, Vector(0, 1)}})), Catch::Contains("sweeps through A"));
  // a move through another piece
  CHECK_THAT(problem(slab({{rect(-1, -3, 2, 0)}, {rect(2, -3, 5, 0)}}, {{1, Vector(-10, 0)}, {0, Vector(0, -5)}})),
             Catch::Contains("sweeps through piece 0"));
  // a piece that never leaves
  CHECK_THAT(problem(slab({{rect(-1, -3, 5, 0)}}, {{0, Vector(0, -1)}})), Catch::Contains("piece 0 never leaves the box"));
  CHECK_THAT(problem(slab({{rect(-1, -3, 2, 0)}, {rect(2, -3, 5, 0)}}, {{0, Vector(0, -5)}})), Catch::Contains("piece 1 never leaves"));
  // overlapping pieces
  CHECK_THAT(problem(slab({{rect(-1, -3, 3, 0)}, {rect(2, -3, 5, 0)}}, {})), Catch::Contains("overlaps piece 0"));
  // a gap: the pieces do not tile B
  CHECK_THAT(problem(slab({{rect(-1, -3, 2, 0)}, {rect(FT(5) / 2, -3, 5, 0)}}, {{0, Vector(0, -5)}, {1, Vector(0, -5)}})),
             Catch::Contains("do not tile B"));
  // a part outside B (here: into A)
  CHECK_THAT(problem(slab({{rect(-1, -3, 5, 1)}}, {{0, Vector(0, -9)}})), Catch::Contains("not inside B"));
  // a non-convex part: an L
  CGAL::Polygon_2<K> l;
  for(const Point& q : {Point(-1, -3), Point(5, -3), Point(5, 0), Point(2, 0), Point(2, -1), Point(-1, -1)}) l.push_back(q);
  CHECK_THAT(problem(slab({{l, rect(-1, -1, 2, 0)}}, {{0, Vector(0, -9)}})), Catch::Contains("is not convex"));
  // a clockwise part
  CGAL::Polygon_2<K> cw = rect(-1, -3, 5, 0);
  cw.reverse_orientation();
  CHECK_THAT(problem(slab({{cw}}, {{0, Vector(0, -5)}})), Catch::Contains("counter-clockwise"));
  // a move of a piece that does not exist, two pieces with one name
  CHECK_THAT(problem(slab({{rect(-1, -3, 5, 0)}}, {{3, Vector(0, -5)}})), Catch::Contains("no such piece"));
  Plan twins = slab({{rect(-1, -3, 2, 0)}, {rect(2, -3, 5, 0)}}, {});
  twins.pieces[1].id = 0;
  CHECK_THAT(problem(twins), Catch::Contains("two pieces are called 0"));
  // A and B not an instance, a box that does not hold them
  Plan apart = slab({{rect(-1, -3, 5, 0)}}, {{0, Vector(0, -5)}});
  apart.atomic = rect(0, 1, 4, 2);
  CHECK_THAT(problem(apart), Catch::Contains("not a valid instance"));
  Plan small = slab({{rect(-1, -3, 5, 0)}}, {{0, Vector(0, -5)}});
  small.box = CGAL::Iso_rectangle_2<K>(Point(-1, -3), Point(4, 2));
  CHECK_THAT(problem(small), Catch::Contains("do not lie in the box"));
}

TEST_CASE("verifier: B with a hole around A, pieces leaving through the cleared space", "[verify]")
{
  // A = [1, 3]^2 inside the ice block [0, 4]^2: four pieces, the frame cut at A's sides
  Plan p;
  p.atomic = rect(1, 1, 3, 3);
  p.divisible = CGAL::Polygon_with_holes_2<K>(rect(0, 0, 4, 4));
  CGAL::Polygon_2<K> hole = rect(1, 1, 3, 3);
  hole.reverse_orientation();
  p.divisible.add_hole(hole);
  p.box = CGAL::Iso_rectangle_2<K>(Point(0, 0), Point(4, 4));
  p.pieces = {{0, {rect(0, 0, 4, 1)}}, {1, {rect(0, 3, 4, 4)}}, {2, {rect(0, 1, 1, 3)}}, {3, {rect(3, 1, 4, 3)}}};
  p.moves = {{0, Vector(0, -1)}, {1, Vector(0, 1)}, {2, Vector(-1, 0)}, {3, Vector(1, 0)}};
  CHECK(problem(p) == "");
  // the left piece cannot go right: A is in the way
  p.moves[2].translation = Vector(6, 0);
  CHECK_THAT(problem(p), Catch::Contains("sweeps through A"));
  // the left piece leaving downwards before the bottom piece has left: blocked by it
  p.moves = {{2, Vector(0, -5)}};
  CHECK_THAT(problem(p), Catch::Contains("sweeps through piece 0"));
  // a part reaching into the hole (that is, into A)
  p.pieces[0].parts[0] = rect(0, 0, 4, FT(3) / 2);
  CHECK_THAT(problem(p), Catch::Contains("overlaps"));
}

// The overlap tests filter their orientations by interval arithmetic on enclosures of the
// vertices: where two polygons overlap, touch or miss each other by 2^-80 (far below the
// intervals' width at these coordinates, some of them not doubles at all), the exact test must
// decide, in the verifier's kernel, the planners' eager one and Epeck.
TEST_CASE("geometry: overlap tests decide exactly where the intervals cannot", "[verify][geometry]")
{
  namespace PG = DP::internal;
  namespace VG = DP::internal::verification;
  auto check = [](auto kernel_tag) {
    typedef decltype(kernel_tag) EK;
    typedef typename EK::FT EFT;
    typedef typename EK::Point_2 EP;
    typedef std::vector<EP> Ring;
    const EFT tiny = EFT(EFT(1) / EFT(double(1ull << 40)) / EFT(double(1ull << 40)));
    const std::vector<EFT> slants{EFT(0), EFT(EFT(1) / EFT(3)), EFT(EFT(-2) / EFT(7))};
    for(const EFT& dx : slants) // the shared edge: vertical or slanted
      for(int s : {-1, 0, 1}) {
        // p's right edge from (1, 0) to (1 + dx, 1); q's left edge the same, shifted by s * tiny
        const EFT shift = EFT(s) * tiny;
        const Ring p{EP(0, 0), EP(1, 0), EP(EFT(1 + dx), 1), EP(0, 1)};
        const Ring q{EP(EFT(1 + shift), 0), EP(3, 0), EP(3, 1), EP(EFT(1 + dx + shift), 1)};
        const bool expected = s >= 0; // touching (s = 0) or apart: the interiors miss each other
        CHECK(VG::interiors_disjoint<EK>(p, q) == expected);
        CHECK(VG::interiors_disjoint<EK>(q, p) == expected);
        CHECK(PG::interiors_disjoint<EK>(p, q) == expected);
        CHECK(PG::interiors_disjoint<EK>(q, p) == expected);
        // a sweep of q to the left by 2 * tiny reaches into p (q starts at most tiny away)
        const auto v = typename EK::Vector_2(EFT(-2 * tiny), 0);
        const Ring vs = VG::swept_hull<EK>(q, v), ps = PG::swept_hull<EK>(q, v);
        CHECK(VG::interiors_disjoint<EK>(vs, p) == false);
        CHECK(PG::interiors_disjoint<EK>(ps, p) == false);
        const auto w = typename EK::Vector_2(tiny, 0); // to the right: no nearer
        CHECK(VG::interiors_disjoint<EK>(VG::swept_hull<EK>(q, w), p) == expected);
        CHECK(PG::interiors_disjoint<EK>(PG::swept_hull<EK>(q, w), p) == expected);
      }
  };
  check(VG::Kernel());
  check(PG::Exact_kernel());
  check(K());
}

// The planners and the verifier have their own geometry (internal/Planning_geometry_2.h and
// internal/Verification_geometry_2.h), written apart: here they must agree, on seeded convex
// polygons with small integer corners (touching, overlapping, nested, apart, collinear edges).
TEST_CASE("geometry: the planners' and the verifier's helpers agree", "[verify][geometry]")
{
  namespace PG = DP::internal;
  namespace VG = DP::internal::verification;
  typedef std::vector<Point> Ring;
  std::mt19937 rng(20261218);
  std::uniform_int_distribution<int> coord(0, 6);
  auto convex = [&]() {
    for(;;) {
      std::vector<Point> pts;
      for(int k = 0; k < 5; ++k) pts.push_back(Point(coord(rng), coord(rng)));
      Ring hull;
      CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
      if(hull.size() >= 3) return hull;
    }
  };
  auto area = [](const std::vector<Ring>& ts) {
    FT a = 0;
    for(const auto& t : ts) a += CGAL::abs(CGAL::area(t[0], t[1], t[2]));
    return a;
  };
  std::size_t disjoint = 0, overlapping = 0;
  for(int trial = 0; trial < 2000; ++trial) {
    const Ring p = convex(), q = convex();
    const bool a = PG::interiors_disjoint<K>(p, q), b = VG::interiors_disjoint<K>(p, q);
    REQUIRE(a == b);
    (a ? disjoint : overlapping)++;
    const Vector v(coord(rng) - 3, coord(rng) - 3);
    const Ring sp = PG::swept_hull<K>(p, v), sv = VG::swept_hull<K>(p, v);
    REQUIRE(CGAL::Polygon_2<K>(sp.begin(), sp.end()).area() == CGAL::Polygon_2<K>(sv.begin(), sv.end()).area());
    REQUIRE(PG::interiors_disjoint<K>(sp, q) == VG::interiors_disjoint<K>(sv, q));
    // the planners' sweep read off the edges: the same region from the polygon clockwise and
    // with a collinear vertex on each edge, counter-clockwise and simple
    Ring cw(p.rbegin(), p.rend()), collinear;
    for(std::size_t i = 0; i < p.size(); ++i) {
      collinear.push_back(p[i]);
      collinear.push_back(CGAL::midpoint(p[i], p[(i + 1) % p.size()]));
    }
    for(const Ring& r : {cw, collinear}) {
      const Ring s = PG::swept_hull<K>(r, v);
      const CGAL::Polygon_2<K> sweep(s.begin(), s.end());
      REQUIRE(sweep.is_simple());
      REQUIRE(sweep.orientation() == CGAL::COUNTERCLOCKWISE);
      REQUIRE(sweep.area() == CGAL::Polygon_2<K>(sv.begin(), sv.end()).area());
      REQUIRE(PG::interiors_disjoint<K>(s, q) == VG::interiors_disjoint<K>(sv, q));
    }
    const PG::Exact_box<K> bp(p);
    const VG::Exact_box<K> bv(p);
    REQUIRE((bp.x0 == bv.x0 && bp.y0 == bv.y0 && bp.x1 == bv.x1 && bp.y1 == bv.y1));
  }
  CHECK(disjoint > 100);
  CHECK(overlapping > 100);
  // the triangles at odd depth: of A, and of a frame around B with B's hole (every bundled shape)
  for(const auto& name : {"cavity", "dumbbell", "four_notch", "mammoth", "spiral"}) {
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const Ring a(pair.atomic().vertices_begin(), pair.atomic().vertices_end());
    const Ring b(pair.divisible().outer_boundary().vertices_begin(), pair.divisible().outer_boundary().vertices_end());
    const auto bb = pair.divisible().bbox();
    const Ring frame{Point(bb.xmin() - 1, bb.ymin() - 1), Point(bb.xmax() + 1, bb.ymin() - 1), Point(bb.xmax() + 1, bb.ymax() + 1),
                     Point(bb.xmin() - 1, bb.ymax() + 1)};
    for(const std::vector<Ring>& rings : {std::vector<Ring>{a}, std::vector<Ring>{frame, b, a}}) {
      const auto tp = PG::odd_depth_triangles<K>(rings), tv = VG::odd_depth_triangles<K>(rings);
      CHECK(tp.size() == tv.size());
      CHECK(area(tp) == area(tv));
    }
    CHECK(area(PG::odd_depth_triangles<K>({a})) == CGAL::abs(pair.atomic().area()));
  }
}

TEST_CASE("plan JSON: round trip, exact numbers, bad input", "[verify][json]")
{
  const Plan p = slab({{rect(-1, -3, 2, 0)}, {rect(2, -3, FT(5), -1), rect(2, -1, 5, 0)}}, {{1, Vector(4, 0)}, {0, Vector(FT(-1) / 3, -7)}});
  std::ostringstream os;
  DP::write_plan_json(os, p);
  std::istringstream is(os.str());
  const Plan q = DP::read_plan_json<K>(is);
  REQUIRE(q.pieces.size() == 2);
  CHECK(q.pieces[1].parts.size() == 2);
  CHECK(q.pieces[1].parts[1] == p.pieces[1].parts[1]);
  CHECK(q.moves[1].translation == Vector(FT(-1) / 3, -7));
  CHECK(q.atomic == p.atomic);
  CHECK(q.box == p.box);
  // decimals are read exactly, numbers may be JSON numbers
  std::istringstream dec(R"({"format":"divsep-plan-1","atomic":[[0,0],[4,0],[4,2],[0,2]],
    "divisible":{"outer":[[-1,-3],[5,-3],[5,0],[-1,0]],"holes":[]},"box":[[-2,-4],[6,4]],
    "pieces":[{"id":7,"parts":[[["-1","-3"],["5","-3"],["5","0"],["-1","0"]]]}],
    "moves":[{"piece":7,"translation":["0.1","-4.9"]},{"piece":7,"translation":[0,-0.2]}]})");
  const Plan d = DP::read_plan_json<K>(dec);
  CHECK(d.moves[0].translation == Vector(FT(1) / 10, FT(-49) / 10));
  CHECK(DP::verify_plan_2(d).valid); // -3 - 4.9 - 0.2 = -8.1: beyond ymin = -4 exactly
  auto error_of = [](const std::string& text) {
    std::istringstream in(text);
    try {
      DP::read_plan_json<K>(in);
    } catch(const SLB::Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("{not json"), Catch::Contains("not JSON"));
  CHECK_THAT(error_of(R"({"format":"divsep-plan-2"})"), Catch::Contains("not \"divsep-plan-1\""));
  CHECK_THAT(error_of(R"({"format":"divsep-plan-1"})"), Catch::Contains("no \"atomic\""));
  CHECK_THAT(error_of(R"({"format":"divsep-plan-1","atomic":[[0,0],[1],[1,1]]})"), Catch::Contains("not a pair of numbers"));
  CHECK_THAT(error_of(R"({"format":"divsep-plan-1","atomic":[[0,0],["x",0],[1,1]]})"), Catch::Contains("atomic, point 1"));
  CHECK_THAT(error_of(R"({"format":"divsep-plan-1","atomic":[[0,0],[1,0],[1,1]],"divisible":{"outer":[[0,0],[1,0],[1,1]]},
    "box":[[0,0],[1,1]],"pieces":[{"id":-1,"parts":[]}],"moves":[]})"), Catch::Contains("not a non-negative integer"));
}

// ---------------------------------------------------------------------------------------------
// The convex decomposition of box - A, checked by its areas and by the verifier (an
// independent implementation): its full cells, as pieces, must tile B.


namespace {

void check_decomposition(const SLB::Interlocked_pair_2<K>& pair, bool merge, std::size_t lattice = 0)
{
  const auto box = DP::planning_box_2(pair, FT(1) / FT(8));
  const auto d = DP::convex_decomposition_2(pair, box, merge, lattice);
  FT full_area = 0, all_area = 0;
  for(const auto& c : d.cells) {
    REQUIRE(c.polygon.is_simple());
    REQUIRE(c.polygon.is_convex());
    REQUIRE(c.polygon.orientation() == CGAL::COUNTERCLOCKWISE);
    all_area += c.polygon.area();
    if(c.full) full_area += c.polygon.area();
  }
  FT b_area = CGAL::abs(pair.divisible().outer_boundary().area());
  for(auto h = pair.divisible().holes_begin(); h != pair.divisible().holes_end(); ++h) b_area -= CGAL::abs(h->area());
  CHECK(full_area == b_area);
  CHECK(all_area == box.area() - CGAL::abs(pair.atomic().area()));
  if(merge) CHECK(d.cells.size() <= d.triangles);
  else CHECK(d.cells.size() == d.triangles);
  // the cells have disjoint interiors; the full ones tile B (the verifier's judgement)
  for(std::size_t i = 0; i < d.cells.size(); ++i)
    for(std::size_t j = i + 1; j < d.cells.size(); ++j) {
      const std::vector<Point> p(d.cells[i].polygon.vertices_begin(), d.cells[i].polygon.vertices_end());
      const std::vector<Point> q(d.cells[j].polygon.vertices_begin(), d.cells[j].polygon.vertices_end());
      REQUIRE(DP::internal::verification::interiors_disjoint<K>(p, q));
    }
  Plan plan;
  plan.atomic = pair.atomic();
  plan.divisible = pair.divisible();
  plan.box = box;
  for(const auto& c : d.cells)
    if(c.full) plan.pieces.push_back({plan.pieces.size(), {c.polygon}});
  // no moves: the only complaint may be that the pieces stay
  CHECK_THAT(problem(plan), Catch::StartsWith("piece 0 never leaves the box"));
}

} // namespace

TEST_CASE("convex decomposition: convex cells, full ones tiling B, on every bundled shape", "[decomposition]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    check_decomposition(pair, true);
    check_decomposition(pair, false);
    // merging helps: fewer cells than triangles
    const auto box = DP::planning_box_2(pair, FT(1) / FT(8));
    CHECK(DP::convex_decomposition_2(pair, box).cells.size() < DP::convex_decomposition_2(pair, box, false).cells.size());
  }
  for(int n = 3; n <= 6; ++n) check_decomposition(SLB::Interlocked_pair_2<K>(SLB::generate_leaves_2<K>(n)), true);
  // with the Steiner points of a lattice: more triangles once it is fine enough (points inside
  // B, in the empty margin and on the box's sides), the same checks; merged cells never wrap
  // around a Steiner point
  for(const char* name : {"cavity", "spiral", "mammoth"}) {
    INFO(name);
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const auto box = DP::planning_box_2(pair, FT(1) / FT(8));
    for(std::size_t n : {std::size_t(4), std::size_t(16), std::size_t(64)}) {
      INFO(n);
      check_decomposition(pair, true, n);
      check_decomposition(pair, false, n);
      if(n >= 16) CHECK(DP::convex_decomposition_2(pair, box, false, n).triangles > DP::convex_decomposition_2(pair, box, false).triangles); // (4 cells across: every cell meets a ring)
    }
  }
  {
    // a lattice point is inserted only where no ring is near (B's outer ring on the box's sides
    // does not count): A the square [7/2, 9/2]^2 in the box [0, 8]^2, B the rest, 8 cells across: A's ring meets the cells [3, 5]^2, so the 9
    // lattice points (3..5, 3..5) are left out and 72 of the 81 inserted, 32 of them on the
    // box's sides. A triangulation of V points, h of them on the hull, has 2 V - h - 2
    // triangles; two of them lie in A.
    const CGAL::Polygon_2<K> a = rect(FT(7) / 2, FT(7) / 2, FT(9) / 2, FT(9) / 2);
    CGAL::Polygon_with_holes_2<K> b(rect(0, 0, 8, 8));
    CGAL::Polygon_2<K> hole = a;
    hole.reverse_orientation();
    b.add_hole(hole);
    const SLB::Interlocked_pair_2<K> sq(a, b);
    const CGAL::Iso_rectangle_2<K> box(Point(0, 0), Point(8, 8));
    const auto d = DP::convex_decomposition_2(sq, box, false, 8);
    const std::size_t v = 4 + 81 - 9, h = 32;
    CHECK(d.triangles == 2 * v - h - 2 - 2);
  }
  // B only partially around A, and B with a hole around A
  check_decomposition(SLB::Interlocked_pair_2<K>(rect(0, 0, 4, 2), CGAL::Polygon_with_holes_2<K>(rect(-1, -3, 5, 0))), true);
  CGAL::Polygon_with_holes_2<K> block(rect(0, 0, 4, 4));
  CGAL::Polygon_2<K> hole = rect(1, 1, 3, 3);
  hole.reverse_orientation();
  block.add_hole(hole);
  check_decomposition(SLB::Interlocked_pair_2<K>(rect(1, 1, 3, 3), block), true);
}

TEST_CASE("convex decomposition: the Hertel-Mehlhorn step refuses a cycle that turns back", "[decomposition]")
{
  auto same = [](const Point& q) -> const Point& { return q; };
  // P above and Q below share the two edges (0, 0)-(1, 0) and (1, 0)-(2, 0): removing one of
  // them alone would leave the other as a slit the merged cycle runs back along
  const std::vector<Point> P{Point(0, 0), Point(1, 0), Point(2, 0), Point(1, 1)};
  const std::vector<Point> Q{Point(0, 0), Point(1, -1), Point(2, 0), Point(1, 0)};
  CHECK(!DP::internal::merged_if_convex(P, Q, Point(0, 0), Point(1, 0), same));
  CHECK(!DP::internal::merged_if_convex(P, Q, Point(1, 0), Point(2, 0), same));
  // two triangles sharing one edge: a convex square, straight on allowed where it is
  const std::vector<Point> lower{Point(0, 0), Point(1, 0), Point(1, 1)}, upper{Point(0, 0), Point(1, 1), Point(0, 1)};
  const auto m = DP::internal::merged_if_convex(lower, upper, Point(1, 1), Point(0, 0), same);
  REQUIRE(m);
  CHECK(CGAL::Polygon_2<K>(m->begin(), m->end()).is_convex());
  CHECK(m->size() == 4);
  const std::vector<Point> left{Point(0, 0), Point(1, 0), Point(1, 1)}, right{Point(1, 0), Point(2, 0), Point(1, 1)};
  const auto flat = DP::internal::merged_if_convex(left, right, Point(1, 0), Point(1, 1), same);
  REQUIRE(flat); // (1, 0) is straight on between (0, 0) and (2, 0)
  CHECK(flat->size() == 4);
}

TEST_CASE("convex parts of a polygon with holes: convex, disjoint, tiling it, fewer than its triangles", "[decomposition]")
{
  std::vector<CGAL::Polygon_with_holes_2<K>> regions;
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"})
    regions.push_back(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt").divisible());
  for(int n = 3; n <= 5; ++n) regions.push_back(SLB::Interlocked_pair_2<K>(SLB::generate_leaves_2<K>(n)).divisible());
  CGAL::Polygon_with_holes_2<K> block(rect(0, 0, 4, 4)); // two holes, one touching the other's corner
  for(const auto& h : {rect(1, 1, 2, 2), rect(2, 2, 3, 3)}) {
    CGAL::Polygon_2<K> r = h;
    r.reverse_orientation();
    block.add_hole(r);
  }
  regions.push_back(block);
  regions.push_back(CGAL::Polygon_with_holes_2<K>(rect(0, 0, 1, 1))); // convex already: one part
  std::size_t fewer = 0;
  for(const auto& region : regions) {
    const std::vector<CGAL::Polygon_2<K>> parts = DP::internal::convex_parts_of(region), triangles = DP::internal::triangles_of(region);
    FT area = 0;
    for(const auto& c : parts) {
      REQUIRE(c.is_simple());
      REQUIRE(c.is_convex());
      REQUIRE(c.orientation() == CGAL::COUNTERCLOCKWISE);
      area += c.area();
    }
    FT expected = region.outer_boundary().area();
    for(auto h = region.holes_begin(); h != region.holes_end(); ++h) expected -= CGAL::abs(h->area());
    CHECK(area == expected);
    for(std::size_t i = 0; i < parts.size(); ++i)
      for(std::size_t j = i + 1; j < parts.size(); ++j)
        REQUIRE(DP::internal::verification::interiors_disjoint<K>(std::vector<Point>(parts[i].vertices_begin(), parts[i].vertices_end()),
                                                                  std::vector<Point>(parts[j].vertices_begin(), parts[j].vertices_end())));
    // disjoint parts of the right total area inside the region tile it; inside: the union is it
    CGAL::Polygon_set_2<K> u;
    u.join(parts.begin(), parts.end());
    CGAL::Polygon_set_2<K> outside = u;
    outside.difference(region);
    CHECK(outside.is_empty());
    CHECK(parts.size() <= triangles.size());
    if(parts.size() < triangles.size()) ++fewer;
  }
  CHECK(DP::internal::convex_parts_of(regions.back()).size() == 1);
  CHECK(fewer == regions.size()); // (the square: two triangles, one part)
}

TEST_CASE("convex decomposition: a box that does not hold A and B is refused", "[decomposition]")
{
  const SLB::Interlocked_pair_2<K> pair(rect(0, 0, 4, 2), CGAL::Polygon_with_holes_2<K>(rect(-1, -3, 5, 0)));
  CHECK_THROWS_AS(DP::convex_decomposition_2(pair, CGAL::Iso_rectangle_2<K>(Point(0, 0), Point(1, 1))), SLB::Invalid_input);
}

// ---------------------------------------------------------------------------------------------
// Transit squares: known answers by elementary geometry, and on every decomposition the
// defining properties checked exactly (the square in Q, its mirror in P, a side on s).

namespace {

CGAL::Polygon_2<K> polygon(std::initializer_list<Point> pts)
{
  return CGAL::Polygon_2<K>(pts.begin(), pts.end());
}

bool in_closed(const CGAL::Polygon_2<K>& p, const Point& q) { return p.bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE; }

} // namespace

TEST_CASE("transit squares: known answers", "[transit]")
{
  typedef K::Segment_2 Segment;
  // two unit squares: the whole upper one
  const auto up = polygon({Point(0, 0), Point(1, 0), Point(1, 1), Point(0, 1)});
  auto t = DP::transit_square_2(polygon({Point(0, -1), Point(1, -1), Point(1, 0), Point(0, 0)}), &up, Segment(Point(0, 0), Point(1, 0)));
  REQUIRE(t);
  CHECK(t->side_in_segment_units == 1);
  CHECK(t->axis_aligned_side == 1);
  CHECK(t->square[2] == Point(1, 1));
  CHECK(t->mirror[0] == Point(0, -1));
  // a square on the base of a triangle of base b = 2 and height H = 1: side b H / (b + H) = 2/3
  const auto tri = polygon({Point(0, 0), Point(2, 0), Point(1, 1)});
  t = DP::transit_square_2(rect(0, -2, 2, 0), &tri, Segment(Point(0, 0), Point(2, 0)));
  REQUIRE(t);
  CHECK(t->side_in_segment_units == FT(1) / 3); // in units of |d| = 2
  CHECK(t->axis_aligned_side == FT(2) / 3);
  // across the diagonal of the unit square: the square on the hypotenuse of a right isosceles
  // triangle with legs 1 has side sqrt(2) / 3, and holds an axis-aligned square of side 1/3
  const auto upper = polygon({Point(0, 0), Point(1, 1), Point(0, 1)});
  t = DP::transit_square_2(polygon({Point(0, 0), Point(1, 0), Point(1, 1)}), &upper, Segment(Point(0, 0), Point(1, 1)));
  REQUIRE(t);
  CHECK(t->side_in_segment_units == FT(1) / 3);
  CHECK(t->axis_aligned_side == FT(1) / 3);
  // into the exit (no polygon beyond): limited by the mirror in P only
  t = DP::transit_square_2<K>(rect(0, 0, 4, 1), nullptr, Segment(Point(0, 1), Point(4, 1))); // the outside on its left
  REQUIRE(t);
  CHECK(t->side_in_segment_units == FT(1) / 4);
  CHECK(t->axis_aligned_side == 1);
}

TEST_CASE("transit squares: the two-variable linear program equals a scan of all vertex pairs", "[transit]")
{
  typedef DP::internal::Half_plane_2v<FT> H;
  // the scan the incremental algorithm must reproduce: every pair's intersection, the first
  // feasible one with the highest y kept
  auto scan = [](const std::vector<H>& hs) {
    std::optional<std::pair<FT, FT>> best;
    for(std::size_t i = 0; i < hs.size(); ++i)
      for(std::size_t j = i + 1; j < hs.size(); ++j) {
        const FT det = hs[i].a * hs[j].b - hs[i].b * hs[j].a;
        if(det == 0) continue;
        const FT x = (hs[i].c * hs[j].b - hs[i].b * hs[j].c) / det, y = (hs[i].a * hs[j].c - hs[i].c * hs[j].a) / det;
        bool ok = true;
        for(const H& h : hs)
          if(h.a * x + h.b * y < h.c) { ok = false; break; }
        if(ok && (!best || y > best->second)) best = std::make_pair(x, y);
      }
    return best;
  };
  std::mt19937 rng(20261221);
  std::size_t feasible = 0, edges = 0;
  for(int trial = 0; trial < 400; ++trial) {
    // the transit square's bounding triangle (x >= 0, x + y <= 1, y >= 0), then half-planes with
    // small integer coefficients: parallel, repeated and tight ones are frequent
    std::vector<H> hs{{FT(1), FT(0), FT(0)}, {FT(-1), FT(-1), FT(-1)}, {FT(0), FT(1), FT(0)}};
    std::uniform_int_distribution<int> coef(-3, 3), count(0, 12);
    const int m = count(rng);
    for(int k = 0; k < m; ++k) {
      const int a = coef(rng), b = coef(rng);
      hs.push_back({FT(a), FT(b), FT(coef(rng)) / FT(4)});
    }
    if(trial % 5 == 0) hs.push_back({FT(0), FT(-1), FT(-1) / FT(2)}); // y <= 1/2: an optimal edge
    INFO(trial);
    const auto want = scan(hs), got = DP::internal::maximise_second(hs);
    REQUIRE(bool(want) == bool(got));
    if(!want) continue;
    ++feasible;
    CHECK(got->first == want->first);
    CHECK(got->second == want->second);
    // an optimal edge (a horizontal one: feasible points beside the vertex at its height; the
    // vertices' denominators are small, an edge is longer than 1/10000)
    auto feasible_at = [&](const FT& x) {
      for(const H& h : hs)
        if(h.a * x + h.b * want->second < h.c) return false;
      return true;
    };
    if(feasible_at(want->first + FT(1) / 10000) || feasible_at(want->first - FT(1) / 10000)) ++edges;
  }
  CHECK(feasible > 100);
  CHECK(edges > 10);
  // infeasible: y >= 2 in the triangle
  CHECK(!DP::internal::maximise_second(std::vector<H>{{FT(1), FT(0), FT(0)}, {FT(-1), FT(-1), FT(-1)}, {FT(0), FT(1), FT(0)}, {FT(0), FT(1), FT(2)}}));
}

TEST_CASE("transit squares: the square lies in Q, its mirror in P, a side on s, on every decomposition", "[transit]")
{
  std::vector<SLB::Interlocked_pair_2<K>> pairs;
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"})
    pairs.push_back(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt"));
  pairs.emplace_back(rect(0, 0, 4, 2), CGAL::Polygon_with_holes_2<K>(rect(-1, -3, 5, 0)));
  for(const auto& pair : pairs) {
    const auto box = DP::planning_box_2(pair, FT(1) / FT(8));
    const auto d = DP::convex_decomposition_2(pair, box);
    const auto ts = DP::transit_squares_2(d, box);
    std::size_t exits = 0;
    for(const auto& t : ts) {
      const auto& p = d.cells[t.from].polygon;
      CHECK(t.side_in_segment_units > 0);
      CHECK(t.axis_aligned_side > 0);
      for(const Point& c : t.mirror) REQUIRE(in_closed(p, c));
      if(t.to == DP::Transit_square_2<K>::exit) {
        ++exits;
        for(const Point& c : t.square) REQUIRE((box.has_on_unbounded_side(c) || box.has_on_boundary(c)));
      } else {
        for(const Point& c : t.square) REQUIRE(in_closed(d.cells[t.to].polygon, c));
      }
      CHECK(t.shared.has_on(t.square[0]));
      CHECK(t.shared.has_on(t.square[1]));
      CHECK(t.square[0] == t.mirror[3]);
      CHECK(t.square[1] == t.mirror[2]);
    }
    CHECK(exits > 0); // the box's sides are reached
    // the grid: a spanning tree whose smallest square is as large as possible
    const auto g = DP::grid_2<K>(d.cells.size(), ts);
    REQUIRE(g);
    CHECK(g->tree.size() == d.cells.size());
    FT smallest = -1;
    for(std::size_t k : g->tree)
      if(smallest < 0 || ts[k].axis_aligned_side < smallest) smallest = ts[k].axis_aligned_side;
    CHECK(g->width * 2 == smallest);
    // no spanning tree does better: without the squares below the bottleneck the graph falls apart
    std::vector<DP::Transit_square_2<K>> larger;
    for(const auto& t : ts)
      if(t.axis_aligned_side > smallest) larger.push_back(t);
    CHECK_FALSE(DP::grid_2<K>(d.cells.size(), larger));
  }
}

// ---------------------------------------------------------------------------------------------
// The planner (upper_bound_2, the paper's Algorithm 1 made exact): every plan goes through the
// verifier (planned without the planner's own check, judged here), and through checks of what
// the verifier does not know: each piece lies in its grid cell and in its convex polygon, each
// polygon's grid is at least twice the paper's width and starts in its transit square.

namespace {

DP::Upper_bound_2<K> checked_upper_bound(const SLB::Interlocked_pair_2<K>& pair, DP::Upper_bound_options<K> o = {})
{
  o.verify = false;
  o.grouping = DP::Grouping::none; // the grid plan alone (grouped plans: checked_grouped below)
  DP::Upper_bound_2<K> ub = DP::upper_bound_2(pair, o);
  const DP::Plan_verdict v = DP::verify_plan_2(ub.plan);
  INFO("verifier: " << v.problem);
  REQUIRE(v.valid);
  CHECK(DP::is_plan_for(ub.plan, pair));
  CHECK(ub.plan.box == DP::planning_box_2(pair, o.margin));
  REQUIRE(ub.component_cell.size() == ub.pieces());
  REQUIRE(ub.component_polygon.size() == ub.pieces());
  REQUIRE(ub.polygon_width.size() == ub.decomposition.cells.size());
  REQUIRE(ub.polygon_origin.size() == ub.decomposition.cells.size());
  for(std::size_t k = 0; k < ub.pieces(); ++k) {
    const std::size_t p = ub.component_polygon[k];
    REQUIRE(ub.decomposition.cells[p].full);
    const FT w = ub.polygon_width[p];
    REQUIRE(w >= 2 * ub.grid.width);
    const Point origin = ub.polygon_origin[p];
    const DP::Grid_cell_2 c = ub.component_cell[k];
    const FT x0 = origin.x() + FT(double(c.i)) * w, y0 = origin.y() + FT(double(c.j)) * w;
    const CGAL::Iso_rectangle_2<K> cell(Point(x0, y0), Point(x0 + w, y0 + w));
    REQUIRE(ub.plan.pieces[k].parts.size() == 1);
    for(const Point& q : ub.plan.pieces[k].parts[0].vertices()) {
      REQUIRE_FALSE(cell.has_on_unbounded_side(q));
      REQUIRE(ub.decomposition.cells[p].polygon.bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE);
    }
  }
  for(const auto& m : ub.plan.moves) {
    REQUIRE(m.piece < ub.pieces());
    REQUIRE(m.translation != CGAL::NULL_VECTOR);
  }
  // each polygon's grid cell (0, 0) lies in its transit square towards the exit
  for(std::size_t p = 0; p < ub.decomposition.cells.size(); ++p) {
    const auto& sq = ub.transit_squares[ub.parent_square[p]];
    const CGAL::Polygon_2<K> mirror(sq.mirror.begin(), sq.mirror.end());
    const Point origin = ub.polygon_origin[p];
    const FT w = ub.polygon_width[p];
    for(const Point& q : {origin, origin + Vector(w, 0), origin + Vector(w, w), origin + Vector(0, w)}) REQUIRE(mirror.bounded_side(q) != CGAL::ON_UNBOUNDED_SIDE);
  }
  return ub;
}

} // namespace

TEST_CASE("planner: a verified plan on every bundled shape", "[upper]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const auto ub = checked_upper_bound(pair);
    CHECK(ub.pieces() > 1); // every bundled shape is interlocked
    // the planner's own check agrees
    DP::Upper_bound_options<K> none;
    none.grouping = DP::Grouping::none;
    const auto checked = DP::upper_bound_2(pair, none);
    CHECK(checked.verification.valid);
    CHECK(checked.pieces() == ub.pieces());
    CHECK(checked.moves() == ub.moves());
  }
  // without merging (triangles only) and with a margin around the box: still valid
  const auto cavity = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/cavity.wkt");
  DP::Upper_bound_options<K> o;
  o.merge = false;
  checked_upper_bound(cavity, o);
  o.merge = true;
  o.margin = FT(1) / FT(4);
  checked_upper_bound(cavity, o);
  // with the Steiner points of a lattice, merged or not: still valid, on a decomposition with
  // more triangles
  o.margin = 0;
  for(const char* name : {"cavity", "spiral", "mammoth"}) {
    INFO(name);
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    for(bool merge : {true, false}) {
      o.merge = merge;
      o.lattice = 0;
      const std::size_t triangles = checked_upper_bound(pair, o).decomposition.triangles;
      o.lattice = 24;
      CHECK(checked_upper_bound(pair, o).decomposition.triangles > triangles);
    }
  }
}

namespace {

// the SVG's width and height, and every point of its paths' M and L commands
struct Svg_points
{
  double width = 0, height = 0;
  std::vector<std::pair<double, double>> points;
  explicit Svg_points(const std::string& svg)
  {
    std::smatch m;
    if(std::regex_search(svg, m, std::regex("<svg [^>]*width=\"([0-9.]+)\" height=\"([0-9.]+)\""))) {
      width = std::stod(m[1]);
      height = std::stod(m[2]);
    }
    const std::regex point("[ML](-?[0-9.]+) (-?[0-9.]+)");
    for(auto it = std::sregex_iterator(svg.begin(), svg.end(), point); it != std::sregex_iterator(); ++it)
      points.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
  }
  bool all_in_view() const
  {
    for(const auto& p : points)
      if(p.first < 0 || p.first > width || p.second < 0 || p.second > height) return false;
    return !points.empty();
  }
};

} // namespace

TEST_CASE("figures: a piece drawn as one outline, the decomposition's squares in view", "[upper][svg]")
{
  // two triangles of one piece sharing an edge: its outline is the square's four edges, not six
  DP::Plan_2<K> plan;
  plan.box = K::Iso_rectangle_2(Point(-4, -4), Point(8, 8));
  auto polygon = [](std::vector<Point> v) { return CGAL::Polygon_2<K>(v.begin(), v.end()); };
  plan.atomic = polygon({Point(5, 5), Point(6, 5), Point(6, 6)});
  DP::Piece_2<K> piece{0, {}};
  piece.parts.push_back(polygon({Point(0, 0), Point(2, 0), Point(2, 2)}));
  piece.parts.push_back(polygon({Point(0, 0), Point(2, 2), Point(0, 2)}));
  plan.pieces.push_back(piece);
  std::ostringstream os;
  DP::write_pieces_svg(os, plan, "two triangles");
  const std::string svg = os.str();
  const std::size_t outline = svg.find("fill=\"none\" stroke=\"#37474f\"");
  REQUIRE(outline != std::string::npos);
  const std::string d = svg.substr(outline, svg.find("/>", outline) - outline);
  CHECK(std::count(d.begin(), d.end(), 'M') == 4); // the shared diagonal is not drawn
  CHECK(Svg_points(svg).all_in_view());
  CHECK(svg.find("class=\"path\"") == std::string::npos); // no moves: no path
  // a piece leaving in three moves (up, right, then far out) has its path drawn, up to the view's edge;
  // a piece leaving in one move has none
  plan.moves = {{0, K::Vector_2(0, 3)}, {0, K::Vector_2(4, 0)}, {0, K::Vector_2(100, 0)}};
  DP::Piece_2<K> straight{1, {polygon({Point(-3, -3), Point(-2, -3), Point(-2, -2), Point(-3, -2)})}};
  plan.pieces.push_back(straight);
  plan.moves.push_back({1, K::Vector_2(-50, 0)});
  std::ostringstream with_path;
  DP::write_pieces_svg(with_path, plan, "three moves");
  const std::string ps = with_path.str();
  const std::size_t at = ps.find("class=\"path\"");
  REQUIRE(at != std::string::npos);
  CHECK(ps.find("class=\"path\"", at + 1) == std::string::npos); // one path only
  const std::string pd = ps.substr(at, ps.find("/>", at) - at);
  CHECK(std::count(pd.begin(), pd.end(), 'L') == 3); // the start, then after each move (the last one cut at the view's edge)
  CHECK(Svg_points(ps).all_in_view());
  std::ostringstream no_paths;
  DP::write_pieces_svg(no_paths, plan, "three moves", "", 800, 0);
  CHECK(no_paths.str().find("class=\"path\"") == std::string::npos);
  // the decomposition figure of every bundled shape: the squares (exit squares outside the box too) in view
  for(const char* name : {"cavity", "spiral", "mammoth"}) {
    INFO(name);
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    DP::Upper_bound_options<K> none;
    none.grouping = DP::Grouping::none;
    const auto ub = DP::upper_bound_2(pair, none);
    REQUIRE(ub.verification.valid);
    REQUIRE_FALSE(ub.grid.tree.empty());
    std::ostringstream dec;
    DP::write_decomposition_svg(dec, pair, ub.plan.box, ub.decomposition, ub.transit_squares, &ub.grid, name);
    const Svg_points p(dec.str());
    CHECK(p.all_in_view());
    bool outside_box = false; // some square reaches beyond the box: the view is wider than the box's
    const CGAL::Bbox_2 box = ub.plan.box.bbox();
    for(std::size_t k : ub.grid.tree)
      for(const auto& q : ub.transit_squares[k].square)
        outside_box = outside_box || q.x() < box.xmin() || q.x() > box.xmax() || q.y() < box.ymin() || q.y() > box.ymax();
    CHECK(outside_box);
    std::ostringstream pieces;
    DP::write_pieces_svg(pieces, ub.plan, name);
    CHECK(Svg_points(pieces.str()).all_in_view());
  }
}

TEST_CASE("planner: the leaves shapes of Theorem 3", "[upper]")
{
  for(int n = 3; n <= 8; ++n) {
    INFO("leaves " << n);
    const auto ub = checked_upper_bound(SLB::Interlocked_pair_2<K>(SLB::generate_leaves_2<K>(n)));
    // the lower bound of Theorem 3 holds for any valid plan
    CHECK(ub.pieces() >= static_cast<std::size_t>(n));
  }
}

TEST_CASE("planner: B with holes, B only partly around A, empty space in the box", "[upper]")
{
  // B a slab under A: empty polygons around, one piece suffices in truth
  checked_upper_bound(SLB::Interlocked_pair_2<K>(rect(0, 0, 4, 2), CGAL::Polygon_with_holes_2<K>(rect(-1, -3, 5, 0))));
  // A in a hole of B (B a frame around A), and a frame with a second, empty, hole
  CGAL::Polygon_with_holes_2<K> frame(rect(0, 0, 6, 4));
  CGAL::Polygon_2<K> hole = rect(1, 1, 3, 3);
  hole.reverse_orientation();
  frame.add_hole(hole);
  checked_upper_bound(SLB::Interlocked_pair_2<K>(rect(1, 1, 3, 3), frame));
  CGAL::Polygon_2<K> second = rect(4, 1, 5, 3);
  second.reverse_orientation();
  frame.add_hole(second);
  checked_upper_bound(SLB::Interlocked_pair_2<K>(rect(1, 1, 3, 3), frame));
  // B inside a U-shaped A only (the material of the cavity, nothing outside)
  const CGAL::Polygon_2<K> u = polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(5, 5), Point(5, 1), Point(1, 1), Point(1, 5), Point(0, 5)});
  const auto ub = checked_upper_bound(SLB::Interlocked_pair_2<K>(u, CGAL::Polygon_with_holes_2<K>(rect(1, 1, 5, 4))));
  CHECK(ub.pieces() >= 1);
  // a narrow neck: B = box - A with a thin slot, rational coordinates
  checked_upper_bound(SLB::read_interlocked_pair_wkt<K>("POLYGON((0 0, 10 0, 10 10, 5.05 10, 5.05 3, 4.95 3, 4.95 10, 0 10, 0 0))"));
}

TEST_CASE("planner: seeded random polygons", "[upper]")
{
  std::mt19937 rng(20261214);
  int planned = 0;
  for(int k = 0; k < 40; ++k) {
    const std::string wkt = divsep_test::random_star(rng, 6 + k % 10);
    INFO(wkt);
    if(const auto pair = divsep_test::random_pair<K>(wkt)) {
      checked_upper_bound(*pair);
      ++planned;
    }
  }
  for(int k = 0; k < 20; ++k) {
    const std::string wkt = divsep_test::random_histogram(rng, 3 + k % 6);
    INFO(wkt);
    if(const auto pair = divsep_test::random_pair<K>(wkt)) {
      checked_upper_bound(*pair);
      ++planned;
    }
  }
  CHECK(planned >= 50);
}

TEST_CASE("planner: bad options and limits are refused clearly", "[upper]")
{
  const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/cavity.wkt");
  DP::Upper_bound_options<K> o;
  o.margin = -1;
  CHECK_THROWS_AS(DP::upper_bound_2(pair, o), SLB::Invalid_input);
  CHECK_THROWS_AS(DP::planning_box_2(pair, FT(-1)), SLB::Invalid_input);
  o.margin = 0;
  o.max_components = 10;
  o.grouping = DP::Grouping::none;
  CHECK_THROWS_AS(DP::upper_bound_2(pair, o), std::length_error);
  o.grouping = DP::Grouping::paper;
  CHECK_THROWS_AS(DP::upper_bound_2(pair, o), std::length_error);
  // a grid plan of more moves than allowed (the cavity's has 119): refused the same way
  o.max_components = 400000;
  o.max_moves = 118;
  o.grouping = DP::Grouping::none;
  CHECK_THROWS_WITH(DP::upper_bound_2(pair, o), Catch::Contains("more than 118 moves"));
  o.max_moves = 119;
  CHECK(DP::upper_bound_2(pair, o).moves() == 119);
  o.max_moves = 1000000;
  o.max_components = 10;
  // too fine a grid for the plan without grouping: the peels still take all of the cavity's B
  for(DP::Grouping g : {DP::Grouping::peel, DP::Grouping::paths, DP::Grouping::best}) {
    INFO(DP::to_string(g));
    o.grouping = g;
    const DP::Upper_bound_2<K> ub = DP::upper_bound_2(pair, o);
    CHECK(ub.verification.valid);
    CHECK(DP::verify_plan_2(ub.plan).valid);
    CHECK(ub.pieces_without_grouping == 0);
    CHECK(ub.components() == 0);
    CHECK(ub.pieces() == ub.peel_regions);
    REQUIRE(!ub.tried.empty());
    CHECK(ub.tried.front().first != DP::Grouping::none);
  }
  // ... but not the spiral's: what they leave needs a grid too, finer than 10 components; the
  // path pieces leave less to it
  const auto spiral = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/spiral.wkt");
  o.grouping = DP::Grouping::peel;
  CHECK_THROWS_AS(DP::upper_bound_2(spiral, o), std::length_error);
  o.grouping = DP::Grouping::best;
  const DP::Upper_bound_2<K> along_paths = DP::upper_bound_2(spiral, o);
  CHECK(along_paths.verification.valid);
  CHECK(along_paths.grouping == DP::Grouping::paths);
  CHECK(along_paths.path_regions > 0);
  CHECK(along_paths.components() <= 10);
}

// ---------------------------------------------------------------------------------------------
// Grouping by directional peeling: every grouped plan judged by the verifier, its piece count
// (connected regions + grid components) checked against what the plan holds, and the peel
// region of a hand example equal to the set the ray argument predicts.

namespace {

// the piece count, directly: the connected regions of every plan entry's parts
std::size_t direct_pieces(const DP::Plan_2<K>& plan)
{
  std::size_t direct = 0;
  for(const auto& piece : plan.pieces) {
    CGAL::Polygon_set_2<K> u;
    u.join(piece.parts.begin(), piece.parts.end());
    direct += u.number_of_polygons_with_holes();
  }
  return direct;
}

DP::Upper_bound_2<K> checked_grouped(const SLB::Interlocked_pair_2<K>& pair, DP::Grouping g = DP::Grouping::peel, DP::Upper_bound_options<K> o = {})
{
  o.verify = false;
  o.grouping = g;
  DP::Upper_bound_2<K> ub = DP::upper_bound_2(pair, o);
  const DP::Plan_verdict v = DP::verify_plan_2(ub.plan);
  INFO("verifier: " << v.problem);
  REQUIRE(v.valid);
  CHECK(DP::is_plan_for(ub.plan, pair));
  // the plan: the peel entries, the grouped cells' entries, then one entry per grid component
  REQUIRE(ub.first_component + ub.components() == ub.plan.pieces.size());
  CHECK(ub.first_component <= ub.peel_regions + ub.path_regions + ub.cell_regions + ub.grid_groups);
  std::size_t regions = 0;
  for(std::size_t c : ub.peel_region_counts) regions += c;
  CHECK(regions == ub.peel_regions);
  CHECK(ub.peels.size() == ub.peel_region_counts.size());
  std::size_t groups = 0, group_regions = 0, cells = 0;
  for(const auto& r : ub.grid_rounds) {
    CHECK(r.groups >= 1);
    CHECK(r.regions >= r.groups); // every group holds material
    CHECK(r.cells >= r.groups);
    groups += r.groups;
    group_regions += r.regions;
    cells += r.cells;
  }
  CHECK(group_regions == ub.grid_groups);
  CHECK(cells == ub.grid_cells);
  if(ub.merges == 0) CHECK(ub.first_component >= ub.peels.size() + (ub.grid_rounds.empty() ? 0 : 1));
  CHECK(ub.plan.pieces.size() <= ub.pieces()); // a plan entry holds one region or more
  CHECK(ub.pieces() == ub.peel_regions + ub.path_regions + ub.cell_regions + ub.sliver_regions + ub.grid_groups + ub.components() - ub.merged_regions);
  if(ub.grouping != DP::Grouping::paths) CHECK(ub.path_regions + ub.cell_regions == 0);
  if(ub.plan.pieces.size() <= 400) {
    CHECK(direct_pieces(ub.plan) == ub.pieces());
  }
  if(ub.cell_width != 0) {
    // grouped cells: the paper's single grid everywhere
    CHECK(ub.cell_width == ub.grid.width);
    for(const FT& w : ub.polygon_width) CHECK(w == ub.grid.width);
  } else {
    CHECK(ub.grid_rounds.empty());
  }
  if(ub.grouping == DP::Grouping::paper) CHECK(ub.peels.empty());
  if(g == DP::Grouping::best) {
    // the fewest pieces of the plans made (the plan without grouping first)
    REQUIRE(!ub.tried.empty());
    CHECK(ub.tried.front().first == DP::Grouping::none);
    CHECK(ub.tried.front().second == ub.pieces_without_grouping);
    for(const auto& t : ub.tried) CHECK(ub.pieces() <= t.second);
    CHECK(std::any_of(ub.tried.begin(), ub.tried.end(), [&](const auto& t) { return t.first == ub.grouping && t.second == ub.pieces(); }));
  }
  return ub;
}

// B = [0, 6] x [0, 4] with the holes [1, 3] x [1, 3] (A's place) and [4, 5] x [1, 3] (empty)
CGAL::Polygon_with_holes_2<K> two_hole_frame()
{
  CGAL::Polygon_with_holes_2<K> frame(rect(0, 0, 6, 4));
  CGAL::Polygon_2<K> hole = rect(1, 1, 3, 3), second = rect(4, 1, 5, 3);
  hole.reverse_orientation();
  second.reverse_orientation();
  frame.add_hole(hole);
  frame.add_hole(second);
  return frame;
}

} // namespace

TEST_CASE("peeling: the ray argument on a U-shaped A", "[upper][peel]")
{
  // A = U open at the top, B = its default box [-3/5, 33/5] x [-11/10, 61/10] minus A. Upwards,
  // every point leaves except those under A: x in [0, 1] or [5, 6] below y = 5, x in [1, 5]
  // below y = 1. That is one region (inside the U, around and above it) of area
  // (36/5)^2 - (2 * 61/10 + 4 * 21/10) = 781/25; what is left (under the base) leaves next.
  const CGAL::Polygon_2<K> u = polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(5, 5), Point(5, 1), Point(1, 1), Point(1, 5), Point(0, 5)});
  const SLB::Interlocked_pair_2<K> pair(u);
  const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(pair);
  REQUIRE(box == CGAL::Iso_rectangle_2<K>(Point(FT(-3) / 5, FT(-11) / 10), Point(FT(33) / 5, FT(61) / 10)));
  const K::Vector_2 up(0, 1), far_up(0, 20);
  const auto shadow = DP::shadow_2(u, far_up);
  const auto peel = DP::peel_2(CGAL::Polygon_set_2<K>(pair.divisible()), shadow, up, far_up);
  REQUIRE(peel.regions.size() == 1);
  CHECK(peel.area == FT(781) / 25);
  CHECK(peel.regions[0].outer_boundary().bounded_side(Point(3, 3)) == CGAL::ON_BOUNDED_SIDE); // inside the U
  CHECK(peel.regions[0].outer_boundary().bounded_side(Point(3, FT(1) / 2)) == CGAL::ON_UNBOUNDED_SIDE); // in A's base
  CHECK(peel.regions[0].outer_boundary().bounded_side(Point(3, FT(-1) / 2)) == CGAL::ON_UNBOUNDED_SIDE); // under it
  // the planner takes that peel first, then the rest in one more: two pieces
  const auto ub = checked_grouped(pair);
  REQUIRE(ub.peels.size() == 2);
  CHECK(ub.peels[0] == up);
  CHECK(ub.peel_region_counts == std::vector<std::size_t>{1, 1});
  CHECK(ub.pieces() == 2);
  CHECK(ub.components() == 0);
}

TEST_CASE("peeling: restarts from the next best first peels take the cavity's B in three pieces", "[upper][peel]")
{
  // The cavity: A = the box [0, 10] x [0, 8] less the trapezoid (2, 3), (8, 3), (7, 8), (3, 8),
  // wider at the bottom. Upwards leave the band above A, the columns beside it and the cavity's
  // part under its opening, x in [3, 7]: the greedy's first peel. What is left is three regions
  // (the band under A and the two wedges of the cavity beside its opening), each a piece: four.
  // Along (-1, 5), the cavity's right side, leave instead the band above, the left column and
  // the parallelogram (4, 3), (8, 3), (7, 8), (3, 8) of the cavity; then the band under A with
  // the right column along +x, and the triangle (2, 3), (4, 3), (3, 8) along (1, 5), its left
  // side: three pieces, which a restart from that first peel finds.
  const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/cavity.wkt");
  DP::Upper_bound_options<K> o;
  o.peel_restarts = 0;
  const auto greedy = checked_grouped(pair, DP::Grouping::peel, o);
  REQUIRE(!greedy.peels.empty());
  CHECK(greedy.peels[0] == K::Vector_2(0, 1));
  CHECK(greedy.pieces() == 4);
  for(std::size_t restarts : {std::size_t(8), std::size_t(1000)}) {
    INFO(restarts);
    o.peel_restarts = restarts;
    const auto ub = checked_grouped(pair, DP::Grouping::peel, o);
    CHECK(ub.pieces() == 3);
    CHECK(ub.components() == 0);
    REQUIRE(ub.peels.size() == 3);
    // first along one of the cavity's slanted sides
    const K::Vector_2 d = ub.peels[0];
    CHECK((CGAL::determinant(d, K::Vector_2(-1, 5)) == 0 || CGAL::determinant(d, K::Vector_2(1, 5)) == 0));
    CHECK(d.y() > 0);
  }
}

TEST_CASE("peeling: verified plans on the bundled shapes, the leaves, odd B, random polygons", "[upper][peel]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const auto peel = checked_grouped(pair);
    CHECK(peel.peel_regions >= 1);
    const auto paper = checked_grouped(pair, DP::Grouping::paper);
    CHECK(paper.cell_width != 0);
    // best: the fewest pieces of the three
    const auto best = checked_grouped(pair, DP::Grouping::best);
    CHECK(best.pieces() <= (std::min)({peel.pieces(), paper.pieces(), best.pieces_without_grouping})); // paths may make fewer
  }
  for(int n = 3; n <= 8; ++n) {
    INFO("leaves " << n);
    // Theorem 3: no valid plan has fewer than n pieces; the regions are counted one by one
    const SLB::Interlocked_pair_2<K> leaves(SLB::generate_leaves_2<K>(n));
    CHECK(checked_grouped(leaves).pieces() >= static_cast<std::size_t>(n));
    CHECK(checked_grouped(leaves, DP::Grouping::paper).pieces() >= static_cast<std::size_t>(n));
  }
  checked_grouped(SLB::Interlocked_pair_2<K>(rect(0, 0, 4, 2), CGAL::Polygon_with_holes_2<K>(rect(-1, -3, 5, 0))));
  const CGAL::Polygon_with_holes_2<K> frame = two_hole_frame();
  checked_grouped(SLB::Interlocked_pair_2<K>(rect(1, 1, 3, 3), frame));
  checked_grouped(SLB::Interlocked_pair_2<K>(rect(1, 1, 3, 3), frame), DP::Grouping::paper);
  std::mt19937 rng(7);
  for(int k = 0; k < 20; ++k) {
    const std::string wkt = k % 2 ? divsep_test::random_star(rng, 6 + k % 9) : divsep_test::random_histogram(rng, 3 + k % 5);
    INFO(wkt);
    if(const auto pair = divsep_test::random_pair<K>(wkt)) {
      checked_grouped(*pair);
      checked_grouped(*pair, DP::Grouping::paper);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Grouped grid cells (the paper's Algorithm 2): the cells' classification against Boolean
// operations, hand-computed rounds on an aligned grid, a pocket that needs a path of two
// translations, and bad arguments.

namespace {

// A and B with B given (so the box is B's bounding square): B = the square minus A
SLB::Interlocked_pair_2<K> in_square(const CGAL::Polygon_2<K>& a, FT x0, FT y0, FT x1, FT y1)
{
  CGAL::Polygon_with_holes_2<K> b(rect(x0, y0, x1, y1));
  CGAL::Polygon_2<K> hole = a;
  if(hole.orientation() == CGAL::COUNTERCLOCKWISE) hole.reverse_orientation();
  b.add_hole(hole);
  return SLB::Interlocked_pair_2<K>(a, b);
}

DP::Plan_2<K> empty_plan(const SLB::Interlocked_pair_2<K>& pair)
{
  DP::Plan_2<K> plan;
  plan.atomic = pair.atomic();
  plan.divisible = pair.divisible();
  plan.box = DP::planning_box_2(pair);
  return plan;
}

} // namespace

TEST_CASE("grouped cells: the cells' classification equals the one by Boolean operations", "[upper][grid]")
{
  std::mt19937 rng(11);
  int tested = 0;
  for(int k = 0; k < 12; ++k) {
    const std::string wkt = k % 2 ? divsep_test::random_star(rng, 5 + k) : divsep_test::random_histogram(rng, 3 + k % 4);
    INFO(wkt);
    const auto pair = divsep_test::random_pair<K>(wkt);
    if(!pair) continue;
    ++tested;
    const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(*pair);
    const FT w = (box.xmax() - box.xmin()) / FT(7 + k % 5) + FT(1) / FT(1000 + k); // cells beyond the box too
    const auto g = DP::cell_grid_2(pair->atomic(), {pair->divisible()}, box, w, 10000);
    REQUIRE(g.n * g.n == static_cast<long>(g.size()));
    // the rows on two threads: the same classification
    const auto g2 = DP::cell_grid_2(pair->atomic(), {pair->divisible()}, box, w, 10000, 2);
    CHECK(g2.kind == g.kind);
    CHECK(g2.a_free == g.a_free);
    REQUIRE(FT(static_cast<double>(g.n)) * w >= box.xmax() - box.xmin());
    CGAL::Polygon_set_2<K> a_set(pair->atomic()), b_set(pair->divisible());
    for(long j = 0; j < g.n; ++j)
      for(long i = 0; i < g.n; ++i) {
        const auto cell = rect(g.x0 + FT(static_cast<double>(i)) * w, g.y0 + FT(static_cast<double>(j)) * w, g.x0 + FT(static_cast<double>(i + 1)) * w,
                               g.y0 + FT(static_cast<double>(j + 1)) * w);
        auto area_in = [&](const CGAL::Polygon_set_2<K>& s) {
          CGAL::Polygon_set_2<K> x = s;
          x.intersection(cell);
          std::vector<CGAL::Polygon_with_holes_2<K>> ps;
          x.polygons_with_holes(std::back_inserter(ps));
          FT area = 0;
          for(const auto& p : ps) area += DP::internal::area_of(p);
          return area;
        };
        const FT in_b = area_in(b_set);
        const unsigned char kind = in_b == 0 ? DP::Cell_grid_2<K>::empty : (in_b == w * w ? DP::Cell_grid_2<K>::whole : DP::Cell_grid_2<K>::partial);
        CHECK(int(g.kind[g.index(i, j)]) == int(kind));
        CHECK(int(g.a_free[g.index(i, j)]) == int(area_in(a_set) == 0 ? 1 : 0));
      }
  }
  CHECK(tested >= 8);
}

TEST_CASE("grouped cells: the same rounds on one thread and on two", "[upper][grid]")
{
  std::mt19937 rng(23);
  int tested = 0;
  std::size_t into_cleared = 0; // rounds moving into cleared cells (the batched candidates)
  for(int k = 0; k < 10; ++k) {
    const std::string wkt = k % 2 ? divsep_test::random_star(rng, 6 + k) : divsep_test::random_histogram(rng, 3 + k % 4);
    INFO(wkt);
    const auto pair = divsep_test::random_pair<K>(wkt);
    if(!pair) continue;
    ++tested;
    DP::Plan_2<K> one = empty_plan(*pair), two = empty_plan(*pair);
    const std::vector<std::vector<CGAL::Polygon_2<K>>>* no_parts = nullptr;
    const FT w = (one.box.xmax() - one.box.xmin()) / FT(24 + k);
    for(DP::Grid_grouping_rule rule : {DP::Grid_grouping_rule::paper, DP::Grid_grouping_rule::most_per_piece}) {
      one.pieces.clear(), one.moves.clear(), two.pieces.clear(), two.moves.clear();
      const auto a = DP::grid_grouping_2(pair->atomic(), {pair->divisible()}, w, rule, one, {}, 100000, no_parts, static_cast<std::size_t>(-1),
                                         (std::chrono::steady_clock::time_point::max)(), 1);
      const auto b = DP::grid_grouping_2(pair->atomic(), {pair->divisible()}, w, rule, two, {}, 100000, no_parts, static_cast<std::size_t>(-1),
                                         (std::chrono::steady_clock::time_point::max)(), 2);
      CHECK(a.moved_cells == b.moved_cells);
      REQUIRE(a.rounds.size() == b.rounds.size());
      for(std::size_t r = 0; r < a.rounds.size(); ++r) {
        CHECK(a.rounds[r].direction == b.rounds[r].direction);
        CHECK(a.rounds[r].steps == b.rounds[r].steps);
        CHECK(a.rounds[r].groups == b.rounds[r].groups);
        CHECK(a.rounds[r].cells == b.rounds[r].cells);
        into_cleared += a.rounds[r].steps > 0 ? 1 : 0;
      }
      REQUIRE(one.pieces.size() == two.pieces.size());
      for(std::size_t i = 0; i < one.pieces.size(); ++i) CHECK(one.pieces[i].parts == two.pieces[i].parts);
      REQUIRE(one.moves.size() == two.moves.size());
      for(std::size_t i = 0; i < one.moves.size(); ++i)
        CHECK((one.moves[i].piece == two.moves[i].piece && one.moves[i].translation == two.moves[i].translation));
    }
  }
  CHECK(tested >= 7);
  CHECK(into_cleared > 0);
}

TEST_CASE("grouped cells: the rounds on an aligned grid, computed by hand", "[upper][grid]")
{
  // The U of the peeling test in the square [-1, 7]^2, cells of width 1: no partial cells; A
  // covers 14 cells. Out along +y: everything but the 6 cells under the base (columns 0..5 of
  // row -1), one 4-connected group of 64 - 14 - 6 = 44 cells; -y: 22 cells, +x and -x 29 each,
  // one group each: the paper's rule (fewest groups, then most cells) takes +y. Then the 6 cells
  // under the base leave along +x (the first direction of the tie, all 6 in one group).
  const CGAL::Polygon_2<K> u = polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(5, 5), Point(5, 1), Point(1, 1), Point(1, 5), Point(0, 5)});
  const auto pair = in_square(u, -1, -1, 7, 7);
  DP::Plan_2<K> plan = empty_plan(pair);
  REQUIRE(plan.box == CGAL::Iso_rectangle_2<K>(Point(-1, -1), Point(7, 7)));
  const auto gg = DP::grid_grouping_2(u, {pair.divisible()}, FT(1), DP::Grid_grouping_rule::paper, plan);
  REQUIRE(gg.grid.n == 8);
  std::size_t in_a = 0, whole = 0;
  for(std::size_t c = 0; c < gg.grid.size(); ++c) {
    in_a += gg.grid.a_free[c] ? 0 : 1;
    whole += gg.grid.kind[c] == DP::Cell_grid_2<K>::whole ? 1 : 0;
  }
  CHECK(in_a == 14);
  CHECK(whole == 50);
  REQUIRE(gg.rounds.size() == 2);
  CHECK(gg.rounds[0].direction == 1);
  CHECK(gg.rounds[0].steps == 0);
  CHECK(gg.rounds[0].groups == 1);
  CHECK(gg.rounds[0].regions == 1);
  CHECK(gg.rounds[0].cells == 44);
  CHECK(gg.rounds[1].direction == 0);
  CHECK(gg.rounds[1].cells == 6);
  CHECK(gg.regions() == 2);
  CHECK(gg.moved_cells.size() == 50);
  // all of B moved: the plan is complete
  const auto v = DP::verify_plan_2(plan);
  INFO(v.problem);
  CHECK(v.valid);
  CHECK(plan.pieces.size() == 2);
  // with most material per piece: the same first round (44 cells in one group is the best)
  DP::Plan_2<K> other = empty_plan(pair);
  const auto most = DP::grid_grouping_2(u, {pair.divisible()}, FT(1), DP::Grid_grouping_rule::most_per_piece, other);
  REQUIRE(!most.rounds.empty());
  CHECK(most.rounds[0].cells == 44);
  CHECK(DP::verify_plan_2(other).valid);
}

TEST_CASE("grouped cells: a pocket that no straight motion empties", "[upper][grid]")
{
  // A: the square [0, 10]^2 with an L-shaped tunnel: down from the top (x in [4, 6], y in
  // [4, 10]), then right (x in [6, 9], y in [4, 6]). No ray from p = (17/2, 11/2) in the pocket
  // misses A (one leaving through x = 6 rises at least 5/2 while crossing 5/2, so it meets the
  // pocket's ceiling first), so the material there needs two translations at least.
  const CGAL::Polygon_2<K> a = polygon({Point(0, 0), Point(10, 0), Point(10, 10), Point(6, 10), Point(6, 6), Point(9, 6), Point(9, 4), Point(4, 4),
                                        Point(4, 10), Point(0, 10)});
  const Point p(FT(17) / 2, FT(11) / 2);
  for(const auto& d : DP::default_peel_directions(a))
    CHECK(DP::shadow_2(a, d * (FT(40) / (CGAL::max)(CGAL::abs(d.x()), CGAL::abs(d.y())))).oriented_side(p) == CGAL::ON_POSITIVE_SIDE);
  // aligned cells of width 1 (A covers 100 - 12 - 6 of them): everything moves, the pocket by a
  // path into the cleared shaft
  const auto pair = in_square(a, -1, -1, 11, 11);
  DP::Plan_2<K> plan = empty_plan(pair);
  const auto gg = DP::grid_grouping_2(a, {pair.divisible()}, FT(1), DP::Grid_grouping_rule::paper, plan);
  std::size_t in_a = 0;
  for(std::size_t c = 0; c < gg.grid.size(); ++c) in_a += gg.grid.a_free[c] ? 0 : 1;
  CHECK(in_a == 100 - 12 - 6);
  CHECK(gg.moved_cells.size() == 144 - in_a);
  bool follows = false;
  for(const auto& r : gg.rounds) follows = follows || r.steps > 0;
  CHECK(follows);
  const auto v = DP::verify_plan_2(plan);
  INFO(v.problem);
  REQUIRE(v.valid);
  // the piece with p: at least two moves, not all parallel
  std::size_t with_p = 0;
  for(const auto& piece : plan.pieces) {
    bool has = false;
    for(const auto& part : piece.parts) has = has || part.bounded_side(p) != CGAL::ON_UNBOUNDED_SIDE;
    if(!has) continue;
    ++with_p;
    std::vector<Vector> moves;
    for(const auto& m : plan.moves)
      if(m.piece == piece.id) moves.push_back(m.translation);
    bool turns = false;
    for(std::size_t k = 1; k < moves.size(); ++k) turns = turns || CGAL::determinant(moves[0], moves[k]) != 0;
    CHECK(turns);
  }
  CHECK(with_p >= 1);
  // and through the planner: the paper's grouping and the peeling's leave that pocket by paths
  for(DP::Grouping g : {DP::Grouping::paper, DP::Grouping::peel}) checked_grouped(SLB::Interlocked_pair_2<K>(a), g);
}

TEST_CASE("grouped cells: bad arguments", "[upper][grid]")
{
  const CGAL::Polygon_2<K> u = polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(5, 5), Point(5, 1), Point(1, 1), Point(1, 5), Point(0, 5)});
  const auto pair = in_square(u, -1, -1, 7, 7);
  DP::Plan_2<K> plan = empty_plan(pair);
  CHECK_THROWS_AS(DP::cell_grid_2(u, {pair.divisible()}, plan.box, FT(0), 100), std::invalid_argument);
  CHECK_THROWS_AS(DP::cell_grid_2(u, {pair.divisible()}, plan.box, FT(-1), 100), std::invalid_argument);
  CHECK_THROWS_AS(DP::cell_grid_2(u, {pair.divisible()}, plan.box, FT(1) / 100, 1000), std::length_error);
  CHECK_THROWS_AS(DP::grid_grouping_2(u, {pair.divisible()}, FT(1) / 100, DP::Grid_grouping_rule::paper, plan, {}, 1000), std::length_error);
  CHECK(plan.pieces.empty());
  // no material: nothing moves
  const auto none = DP::grid_grouping_2<K>(u, {}, FT(1), DP::Grid_grouping_rule::paper, plan);
  CHECK(none.rounds.empty());
  CHECK(plan.pieces.empty());
}

// ---------------------------------------------------------------------------------------------
// Merging pieces: hand examples (a merge that must happen, one that must not), and merging
// never breaks a plan of the planner.

TEST_CASE("merging: adjacent pieces with a common way merge, blocked ones do not", "[upper][merge]")
{
  // A: the unit square [1, 2] x [0, 1] on B = [0, 3] x [-1, 0], in the box [-1, 4] x [-2, 3].
  // Pieces: left [0, 1] x [-1, 0], middle [1, 2] x [-1, 0] and right [2, 3] x [-1, 0], each
  // leaving downwards by (0, -5), in this order: all three merge into the first.
  const CGAL::Polygon_2<K> a = rect(1, 0, 2, 1);
  Plan plan;
  plan.atomic = a;
  plan.divisible = CGAL::Polygon_with_holes_2<K>(rect(0, -1, 3, 0));
  plan.box = CGAL::Iso_rectangle_2<K>(Point(-1, -2), Point(4, 3));
  for(int k = 0; k < 3; ++k) {
    plan.pieces.push_back({static_cast<std::size_t>(k), {rect(k, -1, k + 1, 0)}});
    plan.moves.push_back({static_cast<std::size_t>(k), Vector(0, -5)});
  }
  REQUIRE(DP::verify_plan_2(plan).valid);
  Plan merged = plan;
  const auto made_of = DP::merge_pieces_2(merged);
  CHECK(merged.pieces.size() == 1);
  REQUIRE(made_of.size() == 1);
  CHECK(made_of[0] == std::vector<std::size_t>{0, 1, 2});
  CHECK(merged.moves.size() == 1);
  CHECK(DP::verify_plan_2(merged).valid);
  // upwards instead: the middle piece would hit A, so it cannot follow the left one; the right
  // one does not touch the left one (only through the middle)
  Plan up = plan;
  for(auto& m : up.moves) m.translation = Vector(0, 5);
  up.moves[1].translation = Vector(0, -5); // the middle one goes down
  REQUIRE(DP::verify_plan_2(up).valid);
  Plan up_merged = up;
  const auto up_made_of = DP::merge_pieces_2(up_merged);
  CHECK(up_merged.pieces.size() == 2); // right follows middle (down, free), left stays alone
  CHECK(DP::verify_plan_2(up_merged).valid);
  // a plan whose moves are not grouped by piece in the pieces' order: left alone
  Plan interleaved = plan;
  interleaved.moves = {{0, Vector(0, -2)}, {1, Vector(0, -5)}, {0, Vector(0, -3)}, {2, Vector(0, -5)}};
  REQUIRE(DP::verify_plan_2(interleaved).valid);
  CHECK(DP::merge_pieces_2(interleaved).size() == 3);
  CHECK(interleaved.pieces.size() == 3);
}

TEST_CASE("merging: two pieces that can leave together by a new way merge", "[upper][merge]")
{
  // A: a U around the pocket [0, 2] x [0, 1], its arms up to y = 1; box [-2, 4] x [-2, 3].
  // First the upper-left triangle leaves along the diagonal (2, 1) (its lower side slides along
  // it, over the right arm's corner), then the lower-right one straight up. The lower one cannot
  // follow the upper one (it would enter the right arm), but the two together can leave upwards
  // at the first one's time: merged only when merging may take a new way.
  Plan plan;
  plan.atomic = polygon({Point(-1, -1), Point(3, -1), Point(3, 1), Point(2, 1), Point(2, 0), Point(0, 0), Point(0, 1), Point(-1, 1)});
  plan.divisible = CGAL::Polygon_with_holes_2<K>(rect(0, 0, 2, 1));
  plan.box = CGAL::Iso_rectangle_2<K>(Point(-2, -2), Point(4, 3));
  plan.pieces.push_back({0, {polygon({Point(0, 0), Point(2, 1), Point(0, 1)})}});
  plan.pieces.push_back({1, {polygon({Point(0, 0), Point(2, 0), Point(2, 1)})}});
  plan.moves = {{0, Vector(8, 4)}, {1, Vector(0, 5)}};
  REQUIRE(DP::verify_plan_2(plan).valid);
  Plan own_ways = plan;
  CHECK(DP::merge_pieces_2(own_ways).size() == 2);
  // a straight way: right (into the arm) fails, up works, scaled to twice the box's side, 12
  Plan new_way = plan;
  const auto never = (std::chrono::steady_clock::time_point::max)();
  const auto made_of = DP::merge_pieces_2<K>(new_way, nullptr, never, nullptr, {Vector(1, 0), Vector(0, 1)});
  REQUIRE(made_of.size() == 1);
  CHECK(made_of[0] == std::vector<std::size_t>{0, 1});
  REQUIRE(new_way.moves.size() == 1);
  CHECK(new_way.moves[0].translation == Vector(0, 12));
  CHECK(DP::verify_plan_2(new_way).valid);
  // no straight way among those given (right, left): the second piece's way
  Plan later_way = plan;
  CHECK(DP::merge_pieces_2<K>(later_way, nullptr, never, nullptr, {Vector(1, 0), Vector(-1, 0)}).size() == 1);
  REQUIRE(later_way.moves.size() == 1);
  CHECK(later_way.moves[0].translation == Vector(0, 5));
  CHECK(DP::verify_plan_2(later_way).valid);
}

TEST_CASE("merging: two pieces that leave together only along their union's escape path merge", "[upper][merge]")
{
  // A: a block with a corridor, up from the pocket [0, 6/5] x [0, 16/5], then right along
  // [0, 6] x [2, 16/5] out of A; B: the unit square in the pocket's lower left corner, in two
  // halves. The upper half leaves first, up by 9/5 and right; the lower one up by 5/2 and right.
  // Together they can take neither way (up by 9/5 they meet the corridor's floor going right, up
  // by 5/2 its ceiling) nor a straight one, but their union's escape path among A (up by 2 to
  // 11/5, then right) is free: merged only when merging may take escape paths.
  const FT x1 = FT(6) / FT(5), top = FT(16) / FT(5);
  Plan plan;
  plan.atomic = polygon({Point(-1, -1), Point(6, -1), Point(6, 2), Point(x1, 2), Point(x1, 0), Point(0, 0), Point(0, top), Point(6, top),
                         Point(6, 4), Point(-1, 4)});
  plan.divisible = CGAL::Polygon_with_holes_2<K>(rect(0, 0, 1, 1));
  plan.box = CGAL::Iso_rectangle_2<K>(Point(-2, -2), Point(8, 5));
  plan.pieces.push_back({0, {rect(0, FT(1) / FT(2), 1, 1)}});
  plan.pieces.push_back({1, {rect(0, 0, 1, FT(1) / FT(2))}});
  plan.moves = {{0, Vector(0, FT(9) / FT(5))}, {0, Vector(10, 0)}, {1, Vector(0, FT(5) / FT(2))}, {1, Vector(10, 0)}};
  REQUIRE(DP::verify_plan_2(plan).valid);
  const auto never = (std::chrono::steady_clock::time_point::max)();
  const std::vector<Vector> straight = DP::internal::lattice_directions<K>();
  Plan without = plan;
  CHECK(DP::merge_pieces_2<K>(without, nullptr, never, nullptr, straight).size() == 2);
  Plan with = plan;
  const auto made_of = DP::merge_pieces_2<K>(with, nullptr, never, nullptr, straight, true);
  REQUIRE(made_of.size() == 1);
  CHECK(made_of[0] == std::vector<std::size_t>{0, 1});
  const auto v = DP::verify_plan_2(with);
  INFO(v.problem);
  CHECK(v.valid);
  CHECK(with.moves.size() >= 2); // (no straight way out)
  CHECK(with.moves.front().translation != plan.moves.front().translation);
  CHECK(with.moves.front().translation != plan.moves[2].translation);
  // escape paths alone, without straight ways: the same
  Plan alone = plan;
  CHECK(DP::merge_pieces_2<K>(alone, nullptr, never, nullptr, {}, true).size() == 1);
  CHECK(DP::verify_plan_2(alone).valid);
  // escape paths among an outline containing A: one that leaves the corridor open (A grown on
  // the far side) finds the same merge; one that narrows the corridor below the union's height
  // finds none (the outline is what the path is looked for among); A's convex hull holds the
  // pieces (less them, they are a hole: no path among it), so A itself is asked: merged
  const CGAL::Polygon_2<K> grown = polygon({Point(-2, -2), Point(6, -2), Point(6, 2), Point(x1, 2), Point(x1, 0), Point(0, 0), Point(0, top),
                                            Point(6, top), Point(6, 5), Point(-2, 5)});
  Plan open = plan;
  REQUIRE(DP::merge_pieces_2<K>(open, nullptr, never, nullptr, {}, true, &grown).size() == 1);
  CHECK(DP::verify_plan_2(open).valid);
  CHECK(open.moves.size() >= 2);
  const FT low = FT(29) / FT(10);
  const CGAL::Polygon_2<K> narrowed = polygon({Point(-1, -1), Point(6, -1), Point(6, 2), Point(x1, 2), Point(x1, 0), Point(0, 0), Point(0, top),
                                               Point(3, top), Point(3, low), Point(4, low), Point(4, top), Point(6, top), Point(6, 4), Point(-1, 4)});
  Plan closed = plan;
  CHECK(DP::merge_pieces_2<K>(closed, nullptr, never, nullptr, {}, true, &narrowed).size() == 2);
  CHECK(DP::verify_plan_2(closed).valid);
  const CGAL::Polygon_2<K> hull = rect(-1, -1, 6, 4);
  Plan holding = plan;
  CHECK(DP::merge_pieces_2<K>(holding, nullptr, never, nullptr, {}, true, &hull).size() == 1);
  CHECK(DP::verify_plan_2(holding).valid);
  // an outline that does not contain A (A shifted into the corridor) guides the search only:
  // whatever it finds is checked against A, the plan stays valid
  CGAL::Polygon_2<K> shifted;
  for(const Point& x : plan.atomic.vertices()) shifted.push_back(x + Vector(FT(1) / FT(2), FT(1) / FT(2)));
  Plan wrong = plan;
  DP::merge_pieces_2<K>(wrong, nullptr, never, nullptr, {}, true, &shifted);
  CHECK(DP::verify_plan_2(wrong).valid);
  // an outline beyond the plan's box, or not simple: not used (A itself: the same merge)
  for(const CGAL::Polygon_2<K>& bad : {rect(-3, -3, 7, 6), polygon({Point(-2, -2), Point(8, 5), Point(8, -2), Point(-2, 5)})}) {
    Plan ignored = plan;
    CHECK(DP::merge_pieces_2<K>(ignored, nullptr, never, nullptr, {}, true, &bad).size() == 1);
    CHECK(DP::verify_plan_2(ignored).valid);
  }
  // clockwise outline: the same as counter-clockwise
  CGAL::Polygon_2<K> cw = grown;
  cw.reverse_orientation();
  Plan turned = plan;
  CHECK(DP::merge_pieces_2<K>(turned, nullptr, never, nullptr, {}, true, &cw).size() == 1);
  CHECK(DP::verify_plan_2(turned).valid);
}

// plans of the planner, unmerged, then merged with and without new ways: valid, made of the
// input pieces; on the leaves new ways are taken and give fewer pieces
TEST_CASE("merging with new ways: valid, fewer pieces, on the leaves and the bundled shapes", "[upper][merge]")
{
  auto unmerged = [](const SLB::Interlocked_pair_2<K>& pair, DP::Grouping g) {
    DP::Upper_bound_options<K> o;
    o.grouping = g;
    o.verify = false;
    o.max_merge_pieces = 0;
    o.path_seconds = 1e10; // (no limit: the same plan on any machine)
    return DP::upper_bound_2(pair, o).plan;
  };
  std::size_t before = 0, own = 0, with_ways = 0, later_ways = 0, straight_ways = 0, waited = 0;
  auto check = [&](const SLB::Interlocked_pair_2<K>& pair, DP::Grouping g) {
    const Plan plan = unmerged(pair, g);
    REQUIRE(DP::verify_plan_2(plan).valid);
    Plan a = plan, b = plan;
    DP::merge_pieces_2(a);
    const auto made_of = DP::merge_pieces_2<K>(b, nullptr, (std::chrono::steady_clock::time_point::max)(), nullptr,
                                              DP::default_peel_directions(pair.atomic()));
    const auto va = DP::verify_plan_2(a), vb = DP::verify_plan_2(b);
    INFO(vb.problem);
    CHECK(va.valid);
    CHECK(vb.valid);
    std::size_t covered = 0;
    for(const auto& m : made_of) covered += m.size();
    CHECK(covered == plan.pieces.size());
    before += plan.pieces.size();
    own += a.pieces.size();
    with_ways += b.pieces.size();
    // merged pieces not on their first piece's way: on a later piece's way, or on a straight
    // one that was none of theirs
    auto moves_of = [](const Plan& p, std::size_t id) {
      std::vector<Vector> v;
      for(const auto& m : p.moves)
        if(m.piece == id) v.push_back(m.translation);
      return v;
    };
    for(std::size_t k = 0; k < b.pieces.size(); ++k) {
      const std::vector<Vector> mine = moves_of(b, b.pieces[k].id);
      if(mine == moves_of(plan, plan.pieces[made_of[k][0]].id)) continue;
      bool theirs = false;
      for(std::size_t j : made_of[k]) theirs = theirs || mine == moves_of(plan, plan.pieces[j].id);
      ++(theirs ? later_ways : straight_ways);
    }
    for(const auto& m : made_of) // (a piece that waited for a later one)
      if(std::any_of(m.begin(), m.end(), [&](std::size_t j) { return j < m.front(); })) ++waited;
    // with escape paths, looked for on one thread and on two: the same merges, the same moves
    Plan one = plan, two = plan;
    const auto never = (std::chrono::steady_clock::time_point::max)();
    const auto made_one = DP::merge_pieces_2<K>(one, nullptr, never, nullptr, DP::default_peel_directions(pair.atomic()), true, nullptr, 1);
    const auto made_two = DP::merge_pieces_2<K>(two, nullptr, never, nullptr, DP::default_peel_directions(pair.atomic()), true, nullptr, 2);
    CHECK(made_one == made_two);
    CHECK(made_one.size() <= made_of.size());
    REQUIRE(one.moves.size() == two.moves.size());
    for(std::size_t k = 0; k < one.moves.size(); ++k) {
      CHECK(one.moves[k].piece == two.moves[k].piece);
      CHECK(one.moves[k].translation == two.moves[k].translation);
    }
    CHECK(DP::verify_plan_2(two).valid);
  };
  for(int n = 5; n <= 8; ++n) {
    INFO("leaves " << n);
    check(SLB::Interlocked_pair_2<K>(SLB::generate_leaves_2<K>(n)), DP::Grouping::peel);
  }
  CHECK(with_ways < own);
  CHECK(later_ways > 0);
  for(const char* name : {"cavity", "dumbbell", "spiral"}) {
    INFO(name);
    check(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt"), DP::Grouping::paper);
  }
  check(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/real/camel.wkt"), DP::Grouping::paths);
  CHECK(own < before);
  CHECK(straight_ways > 0);
  CHECK(waited > 0); // (the camel's plan has pieces that merge only by waiting)
}

TEST_CASE("merging: never breaks a plan of the planner", "[upper][merge]")
{
  auto check_merged = [](const SLB::Interlocked_pair_2<K>& pair) {
    DP::Upper_bound_options<K> o;
    o.grouping = DP::Grouping::none;
    o.verify = false;
    auto ub = DP::upper_bound_2(pair, o);
    Plan merged = ub.plan;
    const auto made_of = DP::merge_pieces_2(merged);
    CHECK(merged.pieces.size() == made_of.size());
    CHECK(merged.pieces.size() <= ub.plan.pieces.size());
    std::size_t covered = 0;
    for(const auto& m : made_of) covered += m.size();
    CHECK(covered == ub.plan.pieces.size());
    const auto v = DP::verify_plan_2(merged);
    INFO(v.problem);
    CHECK(v.valid);
    return merged.pieces.size() < ub.plan.pieces.size();
  };
  int fewer = 0;
  for(const char* name : {"cavity", "dumbbell", "four_notch"}) {
    INFO(name);
    fewer += check_merged(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt")) ? 1 : 0;
  }
  CHECK(fewer >= 1);
  std::mt19937 rng(13);
  for(int k = 0; k < 12; ++k) {
    const std::string wkt = k % 2 ? divsep_test::random_star(rng, 6 + k % 7) : divsep_test::random_histogram(rng, 3 + k % 4);
    INFO(wkt);
    if(const auto pair = divsep_test::random_pair<K>(wkt)) check_merged(*pair);
  }
}

TEST_CASE("merging: a piece of many parts is coarsened to its regions' convex parts, the same material", "[upper][merge]")
{
  // a 4 x 4 block of unit squares and, apart, a 3 x 3 one: 25 parts, two regions
  std::vector<CGAL::Polygon_2<K>> parts;
  for(int i = 0; i < 4; ++i)
    for(int j = 0; j < 4; ++j) parts.push_back(rect(i, j, i + 1, j + 1));
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) parts.push_back(rect(10 + i, j, 11 + i, j + 1));
  parts[3].reverse_orientation(); // (either orientation)
  std::vector<CGAL::Polygon_2<K>> coarse = parts;
  DP::internal::coarsen_parts(coarse);
  CHECK(coarse.size() == 2); // the two squares, each convex
  FT area = 0;
  for(const auto& c : coarse) {
    CHECK(c.is_convex());
    CHECK(c.orientation() == CGAL::COUNTERCLOCKWISE);
    area += c.area();
  }
  CHECK(area == 25);
  Plan two;
  two.pieces.push_back({0, coarse});
  CHECK(direct_pieces(two) == 2);
  // an L of 9 unit squares: fewer convex parts than squares, the same area
  std::vector<CGAL::Polygon_2<K>> ell;
  for(int i = 0; i < 5; ++i) ell.push_back(rect(i, 0, i + 1, 1));
  for(int j = 1; j < 5; ++j) ell.push_back(rect(0, j, 1, j + 1));
  DP::internal::coarsen_parts(ell);
  CHECK(ell.size() >= 2);
  CHECK(ell.size() < 9);
  area = 0;
  for(const auto& c : ell) area += CGAL::abs(c.area());
  CHECK(area == 9);
  // at most 8 parts: left as they are
  std::vector<CGAL::Polygon_2<K>> few(parts.begin(), parts.begin() + 8);
  DP::internal::coarsen_parts(few);
  CHECK(few.size() == 8);
}

// ---------------------------------------------------------------------------------------------
// Limits: a deadline never yields a wrong plan. Every stage stops at it; a planner stopped
// before a verified plan throws Time_limit_reached, the stages that can stop cleanly (rounds of
// grouped cells, merges) leave valid plans.

TEST_CASE("limits: the deadline stops the verifier, the planner, the grouped cells and the merging", "[upper][limits]")
{
  typedef std::chrono::steady_clock Clock;
  const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/cavity.wkt");
  DP::Upper_bound_options<K> o;
  o.grouping = DP::Grouping::none;
  o.verify = false;
  const DP::Upper_bound_2<K> ub = DP::upper_bound_2(pair, o);
  REQUIRE(ub.plan.pieces.size() > 1);
  // the verifier: without a deadline complete; with one passed, stopped, proving nothing
  const DP::Plan_verdict whole = DP::verify_plan_2(ub.plan, (Clock::time_point::max)());
  CHECK(whole.valid);
  CHECK(whole.complete);
  CHECK_FALSE(whole.stopped);
  const DP::Plan_verdict past = DP::verify_plan_2(ub.plan, Clock::now());
  CHECK_FALSE(past.valid);
  CHECK(past.stopped);
  CHECK_FALSE(past.complete);
  CHECK_THAT(past.problem, Catch::Contains("time limit"));
  Plan broken = ub.plan; // a violation found before the deadline is still a violation
  broken.moves.clear();
  const DP::Plan_verdict never_leaves = DP::verify_plan_2(broken, Clock::now() + std::chrono::hours(1));
  CHECK_FALSE(never_leaves.valid);
  CHECK_FALSE(never_leaves.stopped);
  CHECK_THAT(never_leaves.problem, Catch::Contains("never leaves"));
  // the planner, with a deadline passed: nothing proven, whatever the grouping
  for(DP::Grouping g : {DP::Grouping::none, DP::Grouping::paper, DP::Grouping::peel, DP::Grouping::best})
    for(bool verify : {true, false}) {
      DP::Upper_bound_options<K> late;
      late.grouping = g;
      late.verify = verify;
      late.deadline = Clock::now();
      INFO(DP::to_string(g) << (verify ? " verified" : ""));
      CHECK_THROWS_AS(DP::upper_bound_2(pair, late), DP::Time_limit_reached);
    }
  // merging with a deadline passed: nothing merged, the plan as it was
  Plan unmerged = ub.plan;
  bool stopped = false;
  const auto made_of = DP::merge_pieces_2(unmerged, nullptr, Clock::now(), &stopped);
  CHECK(stopped);
  CHECK(made_of.size() == ub.plan.pieces.size());
  CHECK(unmerged.pieces.size() == ub.plan.pieces.size());
  CHECK(DP::verify_plan_2(unmerged).valid);
  Plan merged = ub.plan;
  stopped = false;
  DP::merge_pieces_2(merged, nullptr, Clock::now() + std::chrono::hours(1), &stopped);
  CHECK_FALSE(stopped);
  CHECK(merged.pieces.size() < ub.plan.pieces.size()); // (the cavity's grid plan has pieces to merge)
  // grouped cells with a deadline passed: no round, the plan untouched
  const CGAL::Polygon_2<K> u = polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(5, 5), Point(5, 1), Point(1, 1), Point(1, 5), Point(0, 5)});
  const auto upair = in_square(u, -1, -1, 7, 7);
  DP::Plan_2<K> plan = empty_plan(upair);
  const auto gg = DP::grid_grouping_2<K>(u, {upair.divisible()}, FT(1), DP::Grid_grouping_rule::paper, plan, {}, 4000000, nullptr,
                                      static_cast<std::size_t>(-1), Clock::now());
  CHECK(gg.stopped);
  CHECK(gg.rounds.empty());
  CHECK(plan.pieces.empty());
  CHECK(plan.moves.empty());
}

TEST_CASE("limits: whatever the deadline, the planner's answer is a verified plan or Time_limit_reached", "[upper][limits]")
{
  typedef std::chrono::steady_clock Clock;
  for(const char* name : {"cavity", "mammoth"}) {
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    int plans = 0, stops = 0;
    for(int ms : {2, 20, 100, 300, 1000, 3000, 60000}) {
      INFO(name << ", " << ms << " ms");
      DP::Upper_bound_options<K> o;
      o.deadline = Clock::now() + std::chrono::milliseconds(ms);
      try {
        const DP::Upper_bound_2<K> ub = DP::upper_bound_2(pair, o);
        ++plans;
        CHECK(ub.verification.valid);
        CHECK(ub.verification.complete);
        // judged again without the deadline
        CHECK(DP::verify_plan_2(ub.plan).valid);
        CHECK(DP::is_plan_for(ub.plan, pair));
        CHECK(ub.tried.size() + ub.skipped.size() >= 1);
      } catch(const DP::Time_limit_reached& e) {
        ++stops;
        CHECK_THAT(std::string(e.what()), Catch::Contains("the time limit stopped the"));
      }
    }
    CHECK(plans >= 1); // a minute is enough for either
    CHECK(plans + stops == 7);
  }
}

// ---------------------------------------------------------------------------------------------
// The translations of a piece (Translation_space_2): hand-made cases with known answers, each
// path judged by the verifier as a plan (B = the piece, A the obstacle); on random polygons, a
// path is found whenever a straight move out (16 directions) verifies, and every path found verifies.

namespace {

// the plan moving the piece (B) along the path among A, judged by the verifier
DP::Plan_verdict path_verdict(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_2<K>>& piece, const CGAL::Polygon_with_holes_2<K>& b,
                              const CGAL::Iso_rectangle_2<K>& box, const std::vector<Point>& path)
{
  Plan plan;
  plan.atomic = a;
  plan.divisible = b;
  plan.box = box;
  plan.pieces.push_back({0, piece});
  for(const Vector& m : DP::Translation_space_2<K>::moves_of(path)) plan.moves.push_back({0, m});
  return DP::verify_plan_2(plan);
}

struct Escape_case
{
  CGAL::Polygon_2<K> a, piece;
  std::vector<CGAL::Polygon_2<K>> others; // material still present
};

std::optional<std::vector<Point>> escape(const Escape_case& c, const CGAL::Iso_rectangle_2<K>& box)
{
  std::vector<CGAL::Polygon_2<K>> obstacles = DP::convex_parts_2(c.a);
  obstacles.insert(obstacles.end(), c.others.begin(), c.others.end());
  return DP::Translation_space_2<K>({c.piece}, obstacles, box).escape_path();
}

} // namespace

TEST_CASE("translation space: a pocket, a neck, an L-shaped corridor, a slot of the piece's width", "[upper][paths]")
{
  const CGAL::Iso_rectangle_2<K> box(Point(-1, -1), Point(11, 11));
  const CGAL::Polygon_2<K> square = rect(2, 1, 4, 3);
  auto verdict = [&](const Escape_case& c, const std::vector<Point>& path) {
    CGAL::Polygon_with_holes_2<K> b(c.piece);
    return path_verdict(c.a, {c.piece}, b, box, path);
  };
  {
    // a U-shaped pocket: out upwards only, in one move
    const Escape_case u{polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(5, 5), Point(5, 1), Point(1, 1), Point(1, 5), Point(0, 5)}), square, {}};
    const auto path = escape(u, box);
    REQUIRE(path);
    REQUIRE(path->size() == 2);
    CHECK(path->front() == Point(0, 0));
    CHECK(path->back().x() == 0);
    CHECK(path->back().y() > 0);
    const DP::Plan_verdict v = verdict(u, *path);
    INFO(v.problem);
    CHECK(v.valid);
    // with material above the piece's left quarter: around it, in more than one move
    Escape_case blocked = u;
    blocked.others = {rect(1, 4, FT(5) / 2, 5)};
    const auto around = escape(blocked, box);
    REQUIRE(around);
    CHECK(around->size() >= 3);
    const auto free_of_both = [&] {
      std::vector<CGAL::Polygon_2<K>> obstacles = DP::convex_parts_2(blocked.a);
      obstacles.push_back(rect(1, 4, FT(5) / 2, 5));
      return DP::Translation_space_2<K>({square}, obstacles, box);
    }();
    for(std::size_t i = 1; i < around->size(); ++i) CHECK(free_of_both.is_free_segment((*around)[i - 1], (*around)[i]));
    CHECK_FALSE(free_of_both.is_free_segment(Point(0, 0), Point(0, 10))); // straight up meets the material
  }
  {
    // behind a neck narrower than the piece: no way out
    const FT l = FT(5) / 2, r = FT(7) / 2;
    const Escape_case neck{polygon({Point(0, 0), Point(6, 0), Point(6, 6), Point(r, 6), Point(r, 5), Point(5, 5), Point(5, 1), Point(1, 1),
                                    Point(1, 5), Point(l, 5), Point(l, 6), Point(0, 6)}), square, {}};
    CHECK_FALSE(escape(neck, box));
  }
  {
    // an L-shaped corridor: along the lower arm, then up the other; never straight out at once
    const Escape_case l{polygon({Point(0, 0), Point(10, 0), Point(10, 10), Point(6, 10), Point(6, 6), Point(9, 6), Point(9, 4), Point(4, 4),
                                 Point(4, 10), Point(0, 10)}), rect(7, 4, 8, 5), {}};
    const auto path = escape(l, box);
    REQUIRE(path);
    CHECK(path->size() >= 3);
    const DP::Plan_verdict v = verdict(l, *path);
    INFO(v.problem);
    CHECK(v.valid);
    const DP::Translation_space_2<K> space({l.piece}, DP::convex_parts_2(l.a), box);
    for(const Point& out : {Point(0, 20), Point(20, 0), Point(-20, 0), Point(0, -20)}) CHECK_FALSE(space.is_free_segment(Point(0, 0), out));
  }
  {
    // a slot exactly as wide as the piece: out upwards, sliding along both walls (which the
    // verifier accepts: touching is no overlap)
    const Escape_case slot{polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(4, 5), Point(4, 1), Point(2, 1), Point(2, 5), Point(0, 5)}), square, {}};
    const auto path = escape(slot, box);
    REQUIRE(path);
    CHECK(path->size() == 2);
    CHECK(path->back().x() == 0);
    const DP::Plan_verdict v = verdict(slot, *path);
    INFO(v.problem);
    CHECK(v.valid);
    // an L-shaped corridor exactly as wide as the piece: along the walls, around the corner
    const Escape_case tight{polygon({Point(0, 0), Point(10, 0), Point(10, 10), Point(5, 10), Point(5, 5), Point(9, 5), Point(9, 4), Point(4, 4),
                                     Point(4, 10), Point(0, 10)}), rect(7, 4, 8, 5), {}};
    const auto corner = escape(tight, box);
    REQUIRE(corner);
    CHECK(corner->size() >= 3);
    const DP::Plan_verdict w = verdict(tight, *corner);
    INFO(w.problem);
    CHECK(w.valid);
  }
}

TEST_CASE("translation space: bad input, a piece inside an obstacle, the frame", "[upper][paths]")
{
  const CGAL::Iso_rectangle_2<K> box(Point(0, 0), Point(10, 10));
  const CGAL::Polygon_2<K> l_shape = polygon({Point(0, 0), Point(2, 0), Point(2, 1), Point(1, 1), Point(1, 2), Point(0, 2)});
  const CGAL::Polygon_2<K> flat = polygon({Point(0, 0), Point(1, 1), Point(2, 2)});
  CHECK_THROWS_AS(DP::Translation_space_2<K>({}, {rect(0, 0, 1, 1)}, box), SLB::Invalid_input);
  CHECK_THROWS_AS(DP::Translation_space_2<K>({l_shape}, {rect(5, 5, 6, 6)}, box), SLB::Invalid_input);
  CHECK_THROWS_AS(DP::Translation_space_2<K>({rect(0, 0, 1, 1)}, {flat}, box), SLB::Invalid_input);
  // clockwise parts are taken as they are
  CGAL::Polygon_2<K> cw = rect(1, 1, 2, 2);
  cw.reverse_orientation();
  const DP::Translation_space_2<K> free_square({cw}, {rect(5, 5, 6, 6)}, box);
  const auto out = free_square.escape_path();
  REQUIRE(out);
  CHECK(out->size() == 2);
  // the frame: beyond it the piece is a unit beyond the box and the obstacles
  const CGAL::Iso_rectangle_2<K> f = free_square.frame();
  CHECK(f.xmax() == 10 - 1 + 1);
  CHECK(f.xmin() == 0 - 2 - 1);
  CHECK(free_square.forbidden().size() == 1);
  CHECK(free_square.forbidden().front().area() == 4); // [5, 6]^2 + [-2, -1]^2: the square [3, 5]^2
  // a piece overlapping an obstacle has nowhere to go
  CHECK_FALSE(DP::Translation_space_2<K>({rect(5, 5, 7, 7)}, {rect(4, 4, 6, 6)}, box).escape_path());
  // no obstacle at all: out at once
  const auto alone = DP::Translation_space_2<K>({rect(4, 4, 5, 5)}, {}, box).escape_path();
  REQUIRE(alone);
  CHECK(alone->size() == 2);
  // convex parts: triangles of A, as much area
  const auto parts = DP::convex_parts_2(l_shape);
  FT area = 0;
  for(const auto& t : parts) {
    CHECK(t.orientation() == CGAL::COUNTERCLOCKWISE);
    area += t.area();
  }
  CHECK(area == l_shape.area());
}

TEST_CASE("translation space: on random polygons, found when a straight move out verifies, and always verified", "[upper][paths]")
{
  std::mt19937 rng(17);
  int found = 0, straight = 0;
  for(int k = 0; k < 16; ++k) {
    const std::string wkt = k % 2 ? divsep_test::random_star(rng, 6 + k % 7) : divsep_test::random_histogram(rng, 3 + k % 4);
    INFO(wkt);
    const auto pair = divsep_test::random_pair<K>(wkt);
    if(!pair) continue;
    const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(*pair);
    const std::vector<CGAL::Polygon_2<K>> a_parts = DP::convex_parts_2(pair->atomic());
    const std::vector<CGAL::Polygon_2<K>> ice = DP::convex_parts_2(pair->divisible());
    for(std::size_t t = 0; t < ice.size(); t += 3) { // every third triangle of the ice, alone with A
      std::optional<SLB::Interlocked_pair_2<K>> alone;
      try {
        alone.emplace(pair->atomic(), CGAL::Polygon_with_holes_2<K>(ice[t]));
      } catch(const SLB::Invalid_input&) {
        continue; // (a triangle that does not touch A)
      }
      const DP::Translation_space_2<K> space({ice[t]}, a_parts, box);
      const auto path = space.escape_path();
      const FT far = 4 * (box.xmax() - box.xmin());
      bool a_straight_move = false;
      // one straight move out, along 16 directions, judged by the verifier alone
      for(const auto& d : {std::make_pair(1, 0), {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {2, 1}, {1, 2}, {-1, 2}, {-2, 1},
                           {-2, -1}, {-1, -2}, {1, -2}, {2, -1}})
        a_straight_move = a_straight_move ||
                          path_verdict(alone->atomic(), {ice[t]}, alone->divisible(), box, {Point(0, 0), Point(far * d.first, far * d.second)}).valid;
      straight += a_straight_move ? 1 : 0;
      if(a_straight_move) CHECK(path);
      if(!path) continue;
      ++found;
      const DP::Plan_verdict v = path_verdict(alone->atomic(), {ice[t]}, alone->divisible(), box, *path);
      INFO(v.problem);
      CHECK(v.valid);
    }
  }
  CHECK(straight >= 10);
  CHECK(found >= straight);
}

TEST_CASE("translation space: the way out among A alone from one Minkowski sum, against the sums per part and the verifier", "[upper][paths]")
{
  // the hand-made cases: the answers known, every way found judged by the verifier
  const CGAL::Iso_rectangle_2<K> box(Point(-1, -1), Point(11, 11));
  const FT step = DP::internal::snap_step(box);
  const CGAL::Polygon_2<K> square = rect(2, 1, 4, 3);
  auto way = [&](const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& piece) {
    return DP::internal::escape_moves_among_atomic(a, DP::convex_parts_2(a), {piece}, box, step);
  };
  auto valid = [&](const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& piece, const std::vector<Vector>& moves) {
    std::vector<Point> path{Point(0, 0)};
    for(const Vector& m : moves) path.push_back(path.back() + m);
    const DP::Plan_verdict v = path_verdict(a, {piece}, CGAL::Polygon_with_holes_2<K>(piece), box, path);
    INFO(v.problem);
    return v.valid;
  };
  const CGAL::Polygon_2<K> u = polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(5, 5), Point(5, 1), Point(1, 1), Point(1, 5), Point(0, 5)});
  const auto up = way(u, square);
  REQUIRE(up);
  REQUIRE(*up);
  REQUIRE((*up)->size() == 1); // straight up, in one move
  CHECK((*up)->front().x() == 0);
  CHECK((*up)->front().y() > 0);
  CHECK(valid(u, square, **up));
  const FT l = FT(5) / 2, r = FT(7) / 2;
  const CGAL::Polygon_2<K> neck = polygon({Point(0, 0), Point(6, 0), Point(6, 6), Point(r, 6), Point(r, 5), Point(5, 5), Point(5, 1), Point(1, 1),
                                           Point(1, 5), Point(l, 5), Point(l, 6), Point(0, 6)});
  const auto behind = way(neck, square);
  CHECK((!behind || !*behind)); // none (or not decided here)
  CHECK_FALSE(DP::internal::escape_moves({square}, DP::convex_parts_2(neck), {}, box, step, (std::chrono::steady_clock::time_point::max)(), "a test", &neck));
  const CGAL::Polygon_2<K> corridor = polygon({Point(0, 0), Point(10, 0), Point(10, 10), Point(6, 10), Point(6, 6), Point(9, 6), Point(9, 4), Point(4, 4),
                                               Point(4, 10), Point(0, 10)});
  const auto around = way(corridor, rect(7, 4, 8, 5));
  REQUIRE(around);
  REQUIRE(*around);
  CHECK((*around)->size() >= 2);
  CHECK(valid(corridor, rect(7, 4, 8, 5), **around));
  // slots exactly as wide as the piece: found (sliding along both walls) or refused, never invalid
  const CGAL::Polygon_2<K> slot = polygon({Point(0, 0), Point(6, 0), Point(6, 5), Point(4, 5), Point(4, 1), Point(2, 1), Point(2, 5), Point(0, 5)});
  const CGAL::Polygon_2<K> tight = polygon({Point(0, 0), Point(10, 0), Point(10, 10), Point(5, 10), Point(5, 5), Point(9, 5), Point(9, 4), Point(4, 4),
                                            Point(4, 10), Point(0, 10)});
  for(const auto& c : {std::make_pair(slot, square), std::make_pair(tight, rect(7, 4, 8, 5))}) {
    const auto w = way(c.first, c.second);
    if(w && *w) CHECK(valid(c.first, c.second, **w));
  }
  // on random polygons: where the sums per part (Translation_space_2) find no way, none is
  // found; every way found verifies; a way wherever a straight move out verifies
  std::mt19937 rng(29);
  int ways = 0, straight = 0, refused = 0, undecided = 0;
  for(int k = 0; k < 16; ++k) {
    const std::string wkt = k % 2 ? divsep_test::random_star(rng, 6 + k % 7) : divsep_test::random_histogram(rng, 3 + k % 4);
    INFO(wkt);
    const auto pair = divsep_test::random_pair<K>(wkt);
    if(!pair) continue;
    const CGAL::Iso_rectangle_2<K> pbox = DP::planning_box_2(*pair);
    const FT pstep = DP::internal::snap_step(pbox);
    const std::vector<CGAL::Polygon_2<K>> a_parts = DP::convex_parts_2(pair->atomic());
    const std::vector<CGAL::Polygon_2<K>> ice = DP::convex_parts_2(pair->divisible());
    for(std::size_t t = 0; t < ice.size(); t += 3) {
      const auto fast = DP::internal::escape_moves_among_atomic(pair->atomic(), a_parts, {ice[t]}, pbox, pstep);
      const bool by_parts = static_cast<bool>(DP::Translation_space_2<K>({ice[t]}, a_parts, pbox).escape_path());
      const FT far = 4 * (pbox.xmax() - pbox.xmin());
      bool a_straight_move = false;
      for(const Vector& d : DP::internal::lattice_directions<K>())
        a_straight_move = a_straight_move || DP::path_sweep_is_free_2<K>({ice[t]}, {d * far}, a_parts);
      straight += a_straight_move ? 1 : 0;
      if(!fast) {
        ++undecided;
        continue;
      }
      if(!*fast) {
        // refused: where the sums per part find a way (a passage exactly as wide as the piece,
        // closed in the regularised sum), escape_moves() finds it with them
        CHECK_FALSE((a_straight_move && !by_parts));
        if(by_parts) {
          ++refused;
          CHECK(DP::internal::escape_moves({ice[t]}, a_parts, {}, pbox, pstep, (std::chrono::steady_clock::time_point::max)(), "a test", &pair->atomic()));
        }
        continue;
      }
      ++ways;
      CHECK(by_parts);
      std::vector<Point> path{Point(0, 0)};
      for(const Vector& m : **fast) path.push_back(path.back() + m);
      CHECK(DP::path_sweep_is_free_2<K>({ice[t]}, **fast, a_parts));
      // at the end the piece lies beyond a side of the box
      bool left = true, right = true, below = true, above = true;
      for(const Point& q : ice[t].vertices()) {
        const Point e = q + (path.back() - CGAL::ORIGIN);
        left = left && e.x() <= pbox.xmin();
        right = right && e.x() >= pbox.xmax();
        below = below && e.y() <= pbox.ymin();
        above = above && e.y() >= pbox.ymax();
      }
      CHECK((left || right || below || above));
    }
  }
  INFO("ways " << ways << ", straight " << straight << ", refused where the sums per part find one " << refused << ", undecided " << undecided);
  CHECK(straight >= 10);
  CHECK(undecided * 10 <= ways);
  CHECK(refused * 10 <= ways);
  CHECK(ways + refused + undecided >= straight);
}

// ---------------------------------------------------------------------------------------------
// Path peeling: A's shadow along a path against the union of the triangles' sweeps (another
// construction), the regions of a path peel judged by the verifier as one-piece plans, the
// lengthened last move, the sweep test, and the planner with Grouping::paths.

namespace {

// the union of the sweeps of A's triangles along the path reversed: T - p_(i-1) swept by -m_i
CGAL::Polygon_set_2<K> shadow_by_triangles(const CGAL::Polygon_2<K>& a, const std::vector<Vector>& moves)
{
  std::vector<CGAL::Polygon_2<K>> hulls;
  for(const auto& t : DP::convex_parts_2(a)) {
    Vector at = CGAL::NULL_VECTOR;
    for(const Vector& m : moves) {
      std::vector<Point> pts, hull;
      for(const Point& q : t.vertices()) {
        pts.push_back(q - at);
        pts.push_back(q - at - m);
      }
      CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
      hulls.push_back(CGAL::Polygon_2<K>(hull.begin(), hull.end()));
      at = at + m;
    }
  }
  CGAL::Polygon_set_2<K> s;
  s.join(hulls.begin(), hulls.end());
  return s;
}

bool same_set(CGAL::Polygon_set_2<K> a, const CGAL::Polygon_set_2<K>& b)
{
  a.symmetric_difference(b);
  return a.is_empty();
}

} // namespace

TEST_CASE("cell escapes: pieces grown from cells while the union has a way out, verified as plans", "[upper][paths][cells]")
{
  const CGAL::Iso_rectangle_2<K> box(Point(-1, -1), Point(11, 11));
  const FT step = DP::internal::snap_step(box);
  const auto never = (std::chrono::steady_clock::time_point::max)();
  // A: an L-shaped corridor of width 2, up a channel x in [4, 6] from y = 4 to the top, and an arm
  // y in [4, 6] to x = 9
  const CGAL::Polygon_2<K> corridor = polygon({Point(0, 0), Point(10, 0), Point(10, 10), Point(6, 10), Point(6, 6), Point(9, 6), Point(9, 4), Point(4, 4),
                                               Point(4, 10), Point(0, 10)});
  const std::vector<CGAL::Polygon_2<K>> a_parts = DP::convex_parts_2(corridor);
  // the plan of the grown pieces, the last ones first, B the union of the rings: verified
  auto verdict = [&](const std::vector<CGAL::Polygon_2<K>>& rings,
                     const std::vector<std::pair<std::vector<CGAL::Polygon_2<K>>, std::vector<Vector>>>& pieces) {
    Plan plan;
    plan.atomic = corridor;
    CGAL::Polygon_set_2<K> all;
    all.join(rings.begin(), rings.end());
    std::vector<CGAL::Polygon_with_holes_2<K>> b;
    all.polygons_with_holes(std::back_inserter(b));
    REQUIRE(b.size() == 1);
    plan.divisible = b.front();
    plan.box = box;
    for(const auto& [parts, way] : pieces) {
      const std::size_t id = plan.pieces.size();
      plan.pieces.push_back({id, parts});
      for(const Vector& m : way) plan.moves.push_back({id, m});
    }
    return DP::verify_plan_2(plan);
  };
  const std::vector<Vector> up{Vector(0, 20)};
  SECTION("two cells of the channel: one piece, the upper cell's way up")
  {
    const std::vector<CGAL::Polygon_2<K>> rings{rect(4, 7, 6, 9), rect(4, 5, 6, 7)};
    const auto pieces = DP::internal::grown_pieces(corridor, a_parts, rings, {up, up}, {0, 1}, box, step, never);
    REQUIRE(pieces.size() == 1);
    CHECK(pieces[0].first.size() == 2);
    CHECK(pieces[0].second == up);
    const DP::Plan_verdict v = verdict(rings, pieces);
    INFO(v.problem);
    CHECK(v.valid);
  }
  SECTION("a cell of the arm and the corner cell: the union leaves by its own way out of the arm")
  {
    // the arm cell's way: left into the channel, then up; the corner cell rect(4, 4, 6, 6) is
    // given the way up, which the arm cell cannot follow (it sweeps through A above the arm)
    const std::vector<CGAL::Polygon_2<K>> rings{rect(4, 4, 6, 6), rect(6, 4, 7, 6)};
    const auto pieces = DP::internal::grown_pieces(corridor, a_parts, rings, {up, {Vector(-2, 0), Vector(0, 20)}}, {0, 1}, box, step, never);
    // (the union, 3 wide, cannot turn up the channel of width 2: the cells stay two pieces)
    CHECK_FALSE(DP::path_sweep_is_free_2<K>({rings[1]}, up, a_parts));
    REQUIRE(pieces.size() == 2);
    CHECK(pieces[0].second == up);
    const DP::Plan_verdict v = verdict(rings, pieces);
    INFO(v.problem);
    CHECK(v.valid);
  }
  SECTION("two cells of the arm: the union's way from the Minkowski sum of its outline")
  {
    // the first cell given a way the second cannot follow (it turns up into the channel after
    // a unit to the left, the second would then sweep through A); the union, 3/2 wide, leaves
    // by its own way out of the arm
    const std::vector<CGAL::Polygon_2<K>> rings{rect(6, 4, 7, 5), rect(7, 4, FT(15) / 2, 5)};
    const std::vector<Vector> first_way{Vector(-1, 0), Vector(0, 20)};
    CHECK(DP::path_sweep_is_free_2<K>({rings[0]}, first_way, a_parts));
    CHECK_FALSE(DP::path_sweep_is_free_2<K>({rings[1]}, first_way, a_parts));
    const auto outline = DP::internal::outline_of(rings);
    REQUIRE(outline);
    CHECK(outline->area() == FT(3) / 2);
    const auto pieces = DP::internal::grown_pieces(corridor, a_parts, rings, {first_way, {Vector(-3, 0), Vector(0, 20)}}, {0, 1}, box, step, never);
    REQUIRE(pieces.size() == 1);
    CHECK(pieces[0].first.size() == 2);
    CHECK(pieces[0].second.size() >= 2); // left along the arm, then up: never straight out
    const DP::Plan_verdict v = verdict(rings, pieces);
    INFO(v.problem);
    CHECK(v.valid);
  }
  SECTION("a cell that stays (not in the order) is never taken")
  {
    // rect(4, 7, 6, 9) goes up; rect(4, 5, 6, 7) below it stays: the piece may not take it, and
    // the cell below that, not touching the piece, does not join
    const std::vector<CGAL::Polygon_2<K>> rings{rect(4, 7, 6, 9), rect(4, 5, 6, 7), rect(4, 4, 6, 5)};
    const auto pieces = DP::internal::grown_pieces(corridor, a_parts, rings, {up, {}, up}, {0, 2}, box, step, never);
    REQUIRE(pieces.size() == 2);
    CHECK(pieces[0].first.size() == 1);
    CHECK(pieces[1].first.size() == 1);
  }
  SECTION("the time limit: nothing grows, each cell its own piece")
  {
    const std::vector<CGAL::Polygon_2<K>> rings{rect(4, 7, 6, 9), rect(4, 5, 6, 7)};
    const auto pieces = DP::internal::grown_pieces(corridor, a_parts, rings, {up, up}, {0, 1}, box, step, std::chrono::steady_clock::now());
    CHECK(pieces.size() == 2);
  }
  // A's sum with the sums of other material: a cell at the corner of the channel closes the
  // way out of the arm; a cell elsewhere in the arm is passed by
  {
    const CGAL::Polygon_2<K> piece = rect(7, 4, 8, 5);
    const auto alone = DP::internal::escape_moves_among_atomic(corridor, a_parts, {piece}, box, step);
    REQUIRE(alone);
    REQUIRE(*alone);
    const auto closed = DP::internal::escape_moves_among_atomic(corridor, a_parts, {piece}, box, step, {rect(4, 4, 6, 6)});
    CHECK((!closed || !*closed));
    CHECK_FALSE(DP::internal::escape_moves_among_atomic_and(corridor, a_parts, {piece}, {rect(4, 4, 6, 6)}, box, step, never, "a test"));
    const std::vector<CGAL::Polygon_2<K>> aside{rect(8, 5, 9, 6), rect(0, -1, 1, 0)};
    const auto passed = DP::internal::escape_moves_among_atomic_and(corridor, a_parts, {piece}, aside, box, step, never, "a test");
    REQUIRE(passed);
    CHECK(passed->size() >= 2);
    CHECK(DP::path_sweep_is_free_2<K>({piece}, *passed, a_parts));
    CHECK(DP::path_sweep_is_free_2<K>({piece}, *passed, aside));
    // overlapping the piece already: none
    const auto overlapping = DP::internal::escape_moves_among_atomic(corridor, a_parts, {piece}, box, step, {rect(7, 4, 9, 6)});
    CHECK((!overlapping || !*overlapping));
  }
  // pieces of several parts: outline_of() refuses parts that do not make one region
  CHECK_FALSE(DP::internal::outline_of<K>({rect(0, 0, 1, 1), rect(2, 0, 3, 1)}));
  CHECK(DP::internal::outline_of<K>({rect(0, 0, 1, 1), rect(1, 0, 2, 1)})->area() == 2);
  // unions of grid cells: the vertices between two on one line go (the same polygon)
  CHECK(DP::internal::outline_of<K>({rect(0, 0, 1, 1), rect(1, 0, 2, 1)})->size() == 4);
  {
    std::vector<CGAL::Polygon_2<K>> cells, ell;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) cells.push_back(rect(i, j, i + 1, j + 1));
    const auto square = DP::internal::outline_of<K>(cells);
    REQUIRE(square);
    CHECK(square->size() == 4);
    CHECK(square->area() == 9);
    for(int i = 0; i < 4; ++i) ell.push_back(rect(i, 0, i + 1, 1));
    for(int j = 1; j < 4; ++j) ell.push_back(rect(0, j, 1, j + 1));
    const auto l = DP::internal::outline_of<K>(ell);
    REQUIRE(l);
    CHECK(l->size() == 6);
    CHECK(l->area() == 7);
    CHECK(l->is_simple());
    // a triangle with points on its edges: the triangle; a triangle stays one
    const CGAL::Polygon_2<K> dotted = polygon({Point(0, 0), Point(1, 0), Point(2, 0), Point(2, 1), Point(1, FT(1) / FT(2))});
    CHECK(DP::internal::without_straight_vertices(dotted).size() == 3);
    CHECK(DP::internal::without_straight_vertices(dotted).area() == dotted.area());
    CHECK(DP::internal::without_straight_vertices(rect(0, 0, 1, 1)).size() == 4);
  }
}

TEST_CASE("peeling: A's shadow within the box from its upper envelope equals the union of its sweeps there", "[upper][peel]")
{
  int compared = 0;
  std::vector<SLB::Interlocked_pair_2<K>> pairs;
  for(const std::string name : {"cavity", "dumbbell", "four_notch", "mammoth", "spiral", "real/snail", "real/camel"})
    pairs.push_back(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt"));
  std::mt19937 rng(31);
  for(int k = 0; k < 8; ++k)
    if(const auto pair = divsep_test::random_pair<K>(k % 2 ? divsep_test::random_star(rng, 7 + k) : divsep_test::random_histogram(rng, 3 + k % 4)))
      pairs.push_back(*pair);
  for(const auto& pair : pairs) {
    const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(pair);
    CGAL::Polygon_2<K> frame;
    for(int i = 0; i < 4; ++i) frame.push_back(box.vertex(i));
    std::vector<Vector> ds = DP::default_peel_directions(pair.atomic(), 8);
    ds.push_back(Vector(FT(3) / 7, FT(-5) / 11)); // not a lattice direction
    for(const Vector& d : ds) {
      CGAL::Polygon_set_2<K> by_envelope = DP::internal::box_shadow_2(pair.atomic(), d, box);
      CGAL::Polygon_set_2<K> by_sweeps = DP::shadow_2(pair.atomic(), DP::internal::out_of_box<K>(d, box));
      by_envelope.intersection(frame);
      by_sweeps.intersection(frame);
      CHECK(same_set(by_envelope, by_sweeps));
      ++compared;
    }
  }
  CHECK(compared >= 150);
  // the peel of B by either is the same
  const auto mammoth = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/mammoth.wkt");
  const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(mammoth);
  const CGAL::Polygon_set_2<K> b(mammoth.divisible());
  for(const Vector& d : {Vector(0, 1), Vector(1, -2)}) {
    const Vector along = DP::internal::out_of_box<K>(d, box);
    const DP::Peel_2<K> p = DP::peel_2(b, DP::internal::box_shadow_2(mammoth.atomic(), d, box), d, along);
    const DP::Peel_2<K> q = DP::peel_2(b, DP::shadow_2(mammoth.atomic(), along), d, along);
    CHECK(p.area == q.area);
    CHECK(p.regions.size() == q.regions.size());
    CHECK(p.area > 0);
  }
}

TEST_CASE("path peeling: the shadow along a path, the peel's regions, the lengthened path, the sweep test", "[upper][paths]")
{
  const auto cavity = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/cavity.wkt");
  const CGAL::Polygon_2<K>& a = cavity.atomic();
  const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(cavity);
  const std::vector<std::vector<Vector>> paths = {
    {Vector(0, 7)}, {Vector(1, 0), Vector(0, 9)}, {Vector(FT(1) / 3, FT(-1) / 2), Vector(2, 5), Vector(-3, 1)}, {}};
  for(const auto& path : paths) {
    INFO("moves " << path.size());
    CHECK(same_set(DP::path_shadow_2(a, path), shadow_by_triangles(a, path)));
    // as the union of its one-move shadows, each of A moved to where the path is
    CGAL::Polygon_set_2<K> joined;
    Vector at = CGAL::NULL_VECTOR;
    for(const Vector& m : path) {
      CGAL::Polygon_2<K> moved;
      for(const Point& q : a.vertices()) moved.push_back(q - at);
      joined.join(DP::shadow_2(moved, m));
      at = at + m;
    }
    CHECK(same_set(DP::path_shadow_2(a, path), joined));
  }
  CHECK(DP::path_shadow_2(a, {}).is_empty());
  // the wedge of the cavity's pocket (see the example escape_path_2) and its escape path, lengthened
  const Point wedge_points[] = {Point(2, 3), Point(3, 3), Point(3, 8)};
  const CGAL::Polygon_2<K> wedge(wedge_points, wedge_points + 3);
  const auto escape_path = DP::Translation_space_2<K>({wedge}, DP::convex_parts_2(a), box).escape_path();
  REQUIRE(escape_path);
  const std::vector<Vector> moves = DP::lengthened_path_2(DP::Translation_space_2<K>::moves_of(*escape_path), box);
  REQUIRE(moves.size() >= 2);
  Vector total = CGAL::NULL_VECTOR;
  for(const Vector& m : moves) total = total + m;
  const FT w = box.xmax() - box.xmin(), h = box.ymax() - box.ymin();
  CHECK((total.x() >= w || -total.x() >= w || total.y() >= h || -total.y() >= h)); // the whole box beyond a side
  const DP::Path_peel_2<K> peel = DP::path_peel_2(CGAL::Polygon_set_2<K>(cavity.divisible()), DP::path_shadow_2(a, moves), moves);
  REQUIRE(!peel.regions.empty());
  CHECK(peel.moves == moves);
  REQUIRE(peel.areas.size() == peel.regions.size());
  for(std::size_t r = 0; r < peel.regions.size(); ++r) {
    INFO("region " << r);
    CHECK(peel.areas[r] == DP::internal::area_of(peel.regions[r]));
    if(r > 0) CHECK(peel.areas[r] <= peel.areas[r - 1]);
    // every point of the region follows the path among A: the region as a one-piece plan verifies
    Plan plan;
    plan.atomic = a;
    plan.divisible = peel.regions[r];
    plan.box = box;
    plan.pieces.push_back({0, DP::convex_parts_2(peel.regions[r])});
    for(const Vector& m : moves) plan.moves.push_back({0, m});
    const DP::Plan_verdict v = DP::verify_plan_2(plan);
    INFO(v.problem);
    CHECK(v.valid);
    CHECK(DP::path_sweep_is_free_2(plan.pieces[0].parts, moves, DP::convex_parts_2(a)));
  }
  // the wedge follows its own path: it lies in a region
  CGAL::Polygon_set_2<K> regions;
  for(const auto& r : peel.regions) regions.join(r);
  CGAL::Polygon_set_2<K> outside(wedge);
  outside.difference(regions);
  CHECK(outside.is_empty());
  // a straight move out of the pocket's side meets A; a square in its way blocks, one beside does not
  CHECK(!DP::path_sweep_is_free_2<K>({wedge}, {Vector(-10, 0)}, DP::convex_parts_2(a)));
  CHECK(DP::path_sweep_is_free_2<K>({wedge}, {Vector(0, 0)}, {rect(5, 5, 6, 6)}));
  CHECK(!DP::path_sweep_is_free_2<K>({rect(0, 0, 1, 1)}, {Vector(2, 0), Vector(0, 2)}, {rect(2, 1, 3, 2)}));  // the second move
  CHECK(DP::path_sweep_is_free_2<K>({rect(0, 0, 1, 1)}, {Vector(2, 0), Vector(0, 2)}, {rect(0, 2, 1, 3)}));   // beside the path
  CHECK(DP::path_sweep_is_free_2<K>({rect(0, 0, 1, 1)}, {Vector(2, 0)}, {rect(1, 1, 3, 2)}));                 // touching only
  // bad input
  CHECK_THROWS_AS(DP::lengthened_path_2<K>({}, box), SLB::Invalid_input);
  CHECK_THROWS_AS(DP::lengthened_path_2<K>({Vector(1, 0), Vector(0, 0)}, box), SLB::Invalid_input);
  CHECK(DP::lengthened_path_2<K>({Vector(100, 1)}, box) == std::vector<Vector>{Vector(100, 1)}); // long enough already
  // the rounding of the probes' paths: a power of two in (s / 2^17, s / 2^16], to the nearest multiple
  const FT step = DP::internal::snap_step(box);
  const FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  CHECK(step * 65536 <= side);
  CHECK(step * 131072 > side);
  FT unit = step;
  while(unit < 1) unit *= 2;
  while(unit > 1) unit /= 2;
  CHECK(unit == 1);
  for(const Point& q : {Point(FT(1) / 3, FT(-5) / 7), Point(FT(1234567) / 1000, 0), Point(-step / 2, step * 3)}) {
    const Point r = DP::internal::snapped<K>(q, step);
    CHECK(CGAL::abs(r.x() - q.x()) <= step / 2);
    CHECK(CGAL::abs(r.y() - q.y()) <= step / 2);
    CHECK(FT(static_cast<double>(DP::internal::floor_to_long(r.x() / step))) == r.x() / step);
    CHECK(FT(static_cast<double>(DP::internal::floor_to_long(r.y() / step))) == r.y() / step);
  }
  // lengthened by a power of two: 3/2 to 10 in x needs a factor of 20/3, 8 is taken
  const CGAL::Iso_rectangle_2<K> ten(0, 0, 10, 4);
  CHECK(DP::lengthened_path_2<K>({Vector(0, 1), Vector(FT(3) / 2, FT(1) / 7)}, ten) == (std::vector<Vector>{Vector(0, 1), Vector(12, FT(8) / 7)}));
  CHECK(DP::lengthened_path_2<K>({Vector(0, -1), Vector(FT(1) / 4, -5)}, ten) == (std::vector<Vector>{Vector(0, -1), Vector(FT(1) / 4, -5)})); // 5 + 1 > 4
}

TEST_CASE("path peeling: chordal paths through an L-shaped channel, the shadow within a window", "[upper][paths]")
{
  // A: a block with an L-shaped channel of width 2, down from the top and then to the right
  const CGAL::Polygon_2<K> a = polygon({Point(0, 0), Point(10, 0), Point(10, 10), Point(4, 10), Point(4, 4), Point(8, 4), Point(8, 2),
                                        Point(2, 2), Point(2, 10), Point(0, 10)});
  const CGAL::Iso_rectangle_2<K> box(Point(-1, -1), Point(11, 11));
  const DP::internal::Chordal_paths_2<K> chordal(a, box);
  // from the channel's far end: out through the channel, not straight, ending beyond the box
  const Point start(7, 3);
  const auto path = chordal.from(start);
  REQUIRE(path);
  REQUIRE(path->size() >= 4);
  CHECK(path->front() == start);
  CHECK(!box.has_on_bounded_side(path->back()));
  CHECK(box.has_on_unbounded_side(path->back()));
  const std::vector<Vector> moves = DP::Translation_space_2<K>::moves_of(*path);
  bool turns = false;
  for(std::size_t i = 1; i < moves.size(); ++i) turns = turns || CGAL::orientation(moves[i - 1], moves[i]) != CGAL::COLLINEAR;
  CHECK(turns);
  // a small square about the start follows the path among A (each move's sweep against A's
  // triangles; B must touch A for a plan, the square does not), and it lies in the path peel of
  // the channel's material
  const CGAL::Polygon_2<K> square = rect(FT(69) / 10, FT(29) / 10, FT(71) / 10, FT(31) / 10);
  CHECK(DP::path_sweep_is_free_2<K>({square}, moves, DP::convex_parts_2(a)));
  CHECK(!DP::path_sweep_is_free_2<K>({square}, {Vector(0, 20)}, DP::convex_parts_2(a))); // not straight up
  const CGAL::Polygon_2<K> channel = polygon({Point(2, 2), Point(8, 2), Point(8, 4), Point(4, 4), Point(4, 10), Point(2, 10)});
  const CGAL::Polygon_set_2<K> full_shadow = DP::path_shadow_2(a, moves);
  const DP::Path_peel_2<K> peel = DP::path_peel_2(CGAL::Polygon_set_2<K>(channel), full_shadow, moves);
  CGAL::Polygon_set_2<K> regions;
  for(const auto& r : peel.regions) regions.join(r);
  CGAL::Polygon_set_2<K> outside(square);
  outside.difference(regions);
  CHECK(outside.is_empty());
  // the shadow within a window, from A's convex parts (merged or triangles): the same there
  for(const auto& parts : {DP::internal::merged_convex_parts(a), DP::convex_parts_2(a)}) {
    for(const CGAL::Iso_rectangle_2<K>& window : {CGAL::Iso_rectangle_2<K>(Point(5, 1), Point(9, 5)), CGAL::Iso_rectangle_2<K>(Point(1, 6), Point(5, 11)), box}) {
      CGAL::Polygon_2<K> w;
      for(int i = 0; i < 4; ++i) w.push_back(window.vertex(i));
      CGAL::Polygon_set_2<K> windowed = DP::internal::windowed_path_shadow(parts, moves, window), whole = full_shadow;
      windowed.intersection(w);
      whole.intersection(w);
      CHECK(same_set(windowed, whole));
    }
  }
  // from the vertical part: up and out; from inside A, or from beyond the box: none
  const auto up = chordal.from(Point(3, 8));
  REQUIRE(up);
  CHECK(up->back().y() > box.ymax());
  CHECK(!chordal.from(Point(5, 7)));
  CHECK(!chordal.from(Point(20, 20)));
}

TEST_CASE("path peeling: a chamber behind a slot empties in bands beside the piece through the slot", "[upper][paths]")
{
  // A: a block with a chamber [2, 22] x [2, 8] and a slot [19, 21] x [8, 24] up from it; B: the
  // chamber and the slot
  const CGAL::Polygon_2<K> a = polygon({Point(0, 0), Point(24, 0), Point(24, 24), Point(21, 24), Point(21, 8), Point(22, 8), Point(22, 2),
                                        Point(2, 2), Point(2, 8), Point(19, 8), Point(19, 24), Point(0, 24)});
  const CGAL::Polygon_2<K> pocket = polygon({Point(2, 2), Point(22, 2), Point(22, 8), Point(21, 8), Point(21, 24), Point(19, 24), Point(19, 8), Point(2, 8)});
  const CGAL::Iso_rectangle_2<K> box(Point(-1, -1), Point(25, 25));
  const FT step = DP::internal::snap_step(box);
  Plan plan;
  plan.atomic = a;
  plan.divisible = CGAL::Polygon_with_holes_2<K>(pocket);
  plan.box = box;
  CGAL::Polygon_set_2<K> left(pocket);
  // the largest region of the path peel of what is left along `moves` leaves along it
  auto take = [&](const std::vector<Vector>& moves) {
    const DP::Path_peel_2<K> peel = DP::path_peel_2(left, DP::path_shadow_2(a, moves), moves);
    REQUIRE(!peel.regions.empty());
    const CGAL::Polygon_with_holes_2<K> r = peel.regions.front();
    left.difference(r);
    plan.pieces.push_back({plan.pieces.size(), DP::convex_parts_2(r)});
    for(const Vector& m : moves) plan.moves.push_back({plan.pieces.back().id, m});
    return r;
  };
  auto same_rect = [](const CGAL::Polygon_with_holes_2<K>& r, const CGAL::Polygon_2<K>& q) {
    return same_set(CGAL::Polygon_set_2<K>(r), CGAL::Polygon_set_2<K>(q));
  };
  // straight up: the slot and the chamber's strip below it
  const std::vector<Vector> up{Vector(0, 32)};
  const auto slot = take(up);
  CHECK(same_rect(slot, rect(19, 2, 21, 24)));
  // beside it, bands as wide as it: across to where it was, then up; one to each side
  const auto beside = DP::internal::band_paths<K>(slot, up, false, step);
  REQUIRE(beside == (std::vector<std::vector<Vector>>{{Vector(-2, 0), Vector(0, 32)}, {Vector(2, 0), Vector(0, 32)}}));
  // the right one: the chamber's last unit; the band beyond it holds nothing
  const auto right = take(beside[0]);
  CHECK(same_rect(right, rect(21, 2, 22, 8)));
  const auto beyond = DP::internal::band_paths<K>(right, beside[0], true, step);
  REQUIRE(beyond == (std::vector<std::vector<Vector>>{{Vector(-3, 0), Vector(0, 32)}}));
  CHECK(DP::path_peel_2(left, DP::path_shadow_2(a, beyond[0]), beyond[0]).regions.empty());
  // to the left, band after band, each moving two further across first, outwards only
  std::vector<Vector> moves = beside[1];
  for(int k = 1; k <= 9; ++k) {
    INFO("band " << k);
    const auto band = take(moves);
    CHECK(same_rect(band, rect((std::max)(2, 19 - 2 * k), 2, 21 - 2 * k, 8)));
    CHECK(moves == (std::vector<Vector>{Vector(2 * k, 0), Vector(0, 32)}));
    const auto next = DP::internal::band_paths<K>(band, moves, true, step);
    REQUIRE(next.size() == 1);
    moves = next[0];
  }
  CHECK(left.is_empty());
  // eleven pieces: 20 / 2 bands of the chamber (one of them the slot's strip), the last two one unit wide
  CHECK(plan.pieces.size() == 11);
  const DP::Plan_verdict v = DP::verify_plan_2(plan);
  INFO(v.problem);
  CHECK(v.valid);
  // the path stage on its own (greedy, from the probes' escape paths; here in far more pieces
  // than the bands above) takes the whole pocket, and its plan verifies
  DP::Upper_bound_2<K> staged;
  staged.plan.atomic = a;
  staged.plan.divisible = plan.divisible;
  staged.plan.box = box;
  DP::internal::path_peel_plan<K>(a, {plan.divisible}, 1000, 64, 3, (std::chrono::steady_clock::time_point::max)(), staged);
  CHECK(staged.path_regions == staged.plan.pieces.size());
  const DP::Plan_verdict sv = DP::verify_plan_2(staged.plan);
  INFO(sv.problem);
  CHECK(sv.valid);
}

TEST_CASE("path peeling with bands beside the peels: the chamber behind a slot leaves in bands", "[upper][paths]")
{
  // the chamber and slot of the test above, from test/data/shapes/chamber_slot.wkt
  const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_TEST_DATA) + "/shapes/chamber_slot.wkt");
  const CGAL::Polygon_2<K>& a = pair.atomic();
  DP::Upper_bound_2<K> out;
  out.plan.atomic = a;
  out.plan.divisible = pair.divisible();
  out.plan.box = CGAL::Iso_rectangle_2<K>(Point(-1, -1), Point(25, 25));
  // the slot's strip has left straight up (a peel of B): what is left, and the peel's region
  const std::vector<Vector> up{Vector(0, 32)};
  const CGAL::Polygon_with_holes_2<K> slot(rect(19, 2, 21, 24));
  out.plan.pieces.push_back({0, DP::convex_parts_2(slot)});
  out.plan.moves.push_back({0, up.front()});
  CGAL::Polygon_set_2<K> rest(pair.divisible());
  rest.difference(slot);
  std::vector<CGAL::Polygon_with_holes_2<K>> left;
  rest.polygons_with_holes(std::back_inserter(left));
  REQUIRE(left.size() == 2);
  // by hand: the chamber's [2, 19] x [2, 8] in bands 2 wide (the last 1 wide), each across to
  // the slot's strip and up; its [21, 22] x [2, 8] across the other way and up
  DP::internal::path_peel_plan<K>(a, left, 1000, 64, 3, (std::chrono::steady_clock::time_point::max)(), out, (std::chrono::steady_clock::time_point::max)(), {},
                                  nullptr, 1, nullptr, {{slot, up.front()}});
  CHECK(out.path_regions == 10);
  REQUIRE(out.plan.pieces.size() == 11);
  std::vector<std::vector<Vector>> moves(out.plan.pieces.size());
  for(const auto& m : out.plan.moves) moves[m.piece].push_back(m.translation);
  FT area = 0;
  for(std::size_t p = 1; p < out.plan.pieces.size(); ++p) {
    INFO("piece " << p);
    REQUIRE(moves[p].size() == 2);
    CHECK(moves[p][0].y() == 0); // across
    CHECK(moves[p][0].x() != 0);
    CHECK(moves[p][1] == up.front()); // then the slot's way
    CGAL::Polygon_set_2<K> piece;
    for(const auto& part : out.plan.pieces[p].parts) {
      CGAL::Polygon_2<K> c = part;
      if(c.orientation() == CGAL::CLOCKWISE) c.reverse_orientation();
      piece.join(c);
      area += CGAL::abs(part.area());
    }
    CHECK(piece.number_of_polygons_with_holes() == 1);
  }
  CHECK(area == 6 * 18); // all of the chamber beside the strip
  const DP::Plan_verdict v = DP::verify_plan_2(out.plan);
  INFO(v.problem);
  CHECK(v.valid);
  // from upper_bound_2(): the paths plan in as many pieces (the peel plan's grouped cells make
  // as many; the peel plan is kept on a tie), verified
  DP::Upper_bound_options<K> o;
  o.grouping = DP::Grouping::paths;
  o.bands_beside_peels = true;
  const auto r = DP::upper_bound_2(pair, o);
  CHECK(r.verification.valid);
  REQUIRE(r.tried.size() == 3);
  CHECK(r.tried[2] == std::make_pair(DP::Grouping::paths, std::size_t(11)));
  CHECK(r.pieces() == 11);
}

TEST_CASE("path peeling: verified plans with Grouping::paths on the bundled shapes, the leaves, odd B, random polygons", "[upper][paths]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const auto paths = checked_grouped(pair, DP::Grouping::paths);
    // the peel plan made too, the fewer pieces kept (peel on a tie)
    REQUIRE(paths.tried.size() == 3);
    CHECK(paths.tried[1].first == DP::Grouping::peel);
    CHECK(paths.tried[2].first == DP::Grouping::paths);
    CHECK(paths.pieces() == (std::min)(paths.tried[1].second, paths.tried[2].second));
    CHECK(paths.grouping == (paths.tried[2].second < paths.tried[1].second ? DP::Grouping::paths : DP::Grouping::peel));
    // best: paths among the plans it makes, the fewest pieces kept
    const auto best = checked_grouped(pair, DP::Grouping::best);
    CHECK(std::any_of(best.tried.begin(), best.tried.end(), [](const auto& t) { return t.first == DP::Grouping::paths; }));
    if(best.grouping != DP::Grouping::paths) CHECK(best.path_regions == 0);
    // no time for path peeling: the peel plan, whatever the stage would have made
    DP::Upper_bound_options<K> o;
    o.grouping = DP::Grouping::paths;
    o.path_seconds = 0;
    const auto none_made = DP::upper_bound_2(pair, o);
    CHECK(none_made.verification.valid);
    if(none_made.components() + none_made.grid_groups > 0) CHECK(none_made.path_stopped); // the peels left something to it
    CHECK(none_made.path_regions == 0);
    CHECK(none_made.pieces() == paths.tried[1].second);
    CHECK(!paths.path_stopped); // the bundled shapes' path stages end long before 10 s
    // on one thread and on two: the same plan (the stages end long before --path-seconds; the
    // grid's components, the grouped cells' grids and rounds on two threads too)
    for(DP::Grouping g : {DP::Grouping::none, DP::Grouping::paper, DP::Grouping::paths, DP::Grouping::best}) {
      DP::Upper_bound_options<K> one, two;
      one.grouping = two.grouping = g;
      one.threads = 1;
      two.threads = 2;
      const auto a = DP::upper_bound_2(pair, one), b = DP::upper_bound_2(pair, two);
      CHECK(b.verification.valid);
      CHECK(a.tried == b.tried);
      REQUIRE(a.plan.pieces.size() == b.plan.pieces.size());
      for(std::size_t i = 0; i < a.plan.pieces.size(); ++i) CHECK(a.plan.pieces[i].parts == b.plan.pieces[i].parts);
      REQUIRE(a.plan.moves.size() == b.plan.moves.size());
      for(std::size_t i = 0; i < a.plan.moves.size(); ++i)
        CHECK((a.plan.moves[i].piece == b.plan.moves[i].piece && a.plan.moves[i].translation == b.plan.moves[i].translation));
    }
    // the spiral's chamber: every cell's path is blocked by the strip below it, which fits the
    // corridor where the cells do not; probes at the blockers let pieces go along paths
    if(std::string(name) == "spiral") {
      CHECK(paths.grouping == DP::Grouping::paths);
      CHECK(paths.path_regions > 0);
    }
  }
  for(int n = 3; n <= 8; ++n) {
    INFO("leaves " << n);
    const SLB::Interlocked_pair_2<K> leaves(SLB::generate_leaves_2<K>(n));
    CHECK(checked_grouped(leaves, DP::Grouping::paths).pieces() >= static_cast<std::size_t>(n));
  }
  // no material left to the path stage (a slab under a bar), and B with two holes
  CHECK(checked_grouped(SLB::Interlocked_pair_2<K>(rect(0, 0, 4, 2), CGAL::Polygon_with_holes_2<K>(rect(-1, -3, 5, 0))), DP::Grouping::paths).path_regions == 0);
  const CGAL::Polygon_with_holes_2<K> frame = two_hole_frame();
  checked_grouped(SLB::Interlocked_pair_2<K>(rect(1, 1, 3, 3), frame), DP::Grouping::paths);
  std::mt19937 rng(19);
  int planned = 0;
  for(int k = 0; k < 20; ++k) {
    const std::string wkt = k % 2 ? divsep_test::random_star(rng, 6 + k % 9) : divsep_test::random_histogram(rng, 3 + k % 5);
    INFO(wkt);
    if(const auto pair = divsep_test::random_pair<K>(wkt)) {
      checked_grouped(*pair, DP::Grouping::paths);
      ++planned;
    }
  }
  CHECK(planned >= 15);
}

TEST_CASE("path peeling: where the path pieces become smaller than the cells, the plan from there on is tried too", "[upper][paths]")
{
  // the squirrel's curved corridors: its later path pieces are thin strips; at most 24 path
  // pieces, no end by the clock (the plan does not depend on the machine's speed)
  const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/real/squirrel.wkt");
  DP::Upper_bound_options<K> o;
  o.path_seconds = 1e9;
  o.max_path_pieces = 24;
  const auto p = checked_grouped(pair, DP::Grouping::paths, o); // (verified, its pieces recounted)
  REQUIRE(p.path_small_from > 0);
  REQUIRE(p.path_small_from < 24);
  // the plan kept has no more pieces than the one whose path stage ends there
  o.max_path_pieces = p.path_small_from;
  const auto q = checked_grouped(pair, DP::Grouping::paths, o);
  CHECK(q.path_small_from == p.path_small_from); // (the same stage up to there)
  CHECK(p.pieces() <= q.pieces());
  CHECK(p.grouping == DP::Grouping::paths);
}

TEST_CASE("cell escapes: halves of convex cells, the cells' order, verified plans, the stage's end", "[upper][paths][cells]")
{
  // halves: convex, tiling the ring, each shorter than it (its farthest vertices cut apart)
  auto diameter = [](const std::vector<Point>& r) {
    FT d = 0;
    for(const Point& p : r)
      for(const Point& q : r) d = (CGAL::max)(d, CGAL::squared_distance(p, q));
    return d;
  };
  auto area = [](const std::vector<Point>& r) { return CGAL::polygon_area_2(r.begin(), r.end(), K()); };
  std::mt19937 rng(7);
  std::vector<std::vector<Point>> rings{{Point(0, 0), Point(8, 0), Point(8, 1), Point(0, 1)},
                                        {Point(0, 0), Point(1, 0), Point(1, FT(1) / 3)}};
  for(int k = 0; k < 40; ++k) {
    std::vector<Point> pts, hull;
    for(int i = 0; i < 3 + k % 7; ++i) pts.push_back(Point(FT(static_cast<int>(rng() % 1000)) / 7, FT(static_cast<int>(rng() % 1000)) / 9));
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
    if(hull.size() >= 3) rings.push_back(hull);
  }
  for(const auto& r : rings) {
    const auto [a, b] = DP::internal::halves<K>(r);
    REQUIRE(a.size() >= 3);
    REQUIRE(b.size() >= 3);
    CHECK(CGAL::is_convex_2(a.begin(), a.end(), K()));
    CHECK(CGAL::is_convex_2(b.begin(), b.end(), K()));
    CHECK(area(a) > 0);
    CHECK(area(b) > 0);
    CHECK(area(a) + area(b) == area(r));
    CHECK(diameter(a) < diameter(r));
    CHECK(diameter(b) < diameter(r));
    CGAL::Polygon_set_2<K> u;
    u.join(CGAL::Polygon_2<K>(a.begin(), a.end()));
    u.join(CGAL::Polygon_2<K>(b.begin(), b.end()));
    std::vector<CGAL::Polygon_with_holes_2<K>> joined;
    u.polygons_with_holes(std::back_inserter(joined));
    REQUIRE(joined.size() == 1);
    CHECK(joined[0].outer_boundary().area() == area(r)); // (their union: r itself, no gap)
  }
  // the stage alone on all of B, the grid plan for what stays: a plan the verifier accepts
  auto staged = [](const SLB::Interlocked_pair_2<K>& pair, std::size_t halvings, std::chrono::steady_clock::time_point stage_end,
                   std::vector<CGAL::Polygon_with_holes_2<K>>& left) {
    DP::Upper_bound_2<K> out;
    out.plan.atomic = pair.atomic();
    out.plan.divisible = pair.divisible();
    out.plan.box = DP::planning_box_2(pair);
    DP::internal::cell_escape_plan<K>(pair.atomic(), {pair.divisible()}, halvings, (std::chrono::steady_clock::time_point::max)(), stage_end, out, left);
    CHECK(out.cell_regions == out.plan.pieces.size());
    for(const auto& piece : out.plan.pieces) { // (cells, grown into pieces of several)
      REQUIRE(!piece.parts.empty());
      for(const auto& part : piece.parts) CHECK(part.is_convex());
    }
    if(!left.empty()) {
      DP::Upper_bound_options<K> o;
      REQUIRE(DP::internal::grid_plan(pair.atomic(), left, o, out).empty());
    }
    const DP::Plan_verdict v = DP::verify_plan_2(out.plan);
    INFO(v.problem);
    CHECK(v.valid);
    CHECK(DP::is_plan_for(out.plan, pair));
    return out;
  };
  const auto never = (std::chrono::steady_clock::time_point::max)();
  std::vector<CGAL::Polygon_with_holes_2<K>> left;
  // the snail's spiral corridor: no cell of it fits the turns whole; halved, every one leaves
  // along the corridor, the outer ones first (most ways meet cells nearer the exit)
  const auto snail = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/real/snail.wkt");
  const auto s = staged(snail, 4, never, left);
  CHECK(left.empty());
  CHECK(s.cell_regions > 20);
  std::size_t multi = 0;
  std::vector<std::size_t> moves(s.plan.pieces.size(), 0);
  for(const auto& m : s.plan.moves) ++moves[m.piece];
  for(std::size_t k : moves) multi += k > 1 ? 1 : 0;
  CHECK(multi > 10);
  // the paper's spiral: not halved, its chamber's cells stay for the grid plan; halved, they go
  const auto spiral = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/spiral.wkt");
  const auto whole = staged(spiral, 0, never, left);
  CHECK(!left.empty());
  const auto halved = staged(spiral, 4, never, left);
  CHECK(left.empty());
  CHECK(whole.cell_regions < halved.cell_regions);
  // the stage's end passed: every cell stays, the stage says it stopped
  const auto stopped = staged(spiral, 4, std::chrono::steady_clock::now(), left);
  CHECK(stopped.cells_stopped);
  CHECK(stopped.cell_regions == 0);
  FT left_area = 0;
  for(const auto& l : left) left_area += DP::internal::area_of(l);
  CHECK(left_area == DP::internal::area_of(spiral.divisible()));
  // ended at any moment (as its clock reads it): what it made goes, all the rest stays
  for(int ms : {1, 3, 10, 30}) {
    INFO(ms << " ms");
    for(const char* name : {"spiral", "mammoth"})
      staged(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt"), 4,
             std::chrono::steady_clock::now() + std::chrono::milliseconds(ms), left);
  }
  for(const char* name : {"cavity", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    staged(SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt"), 4, never, left);
  }
  for(int n = 3; n <= 8; ++n) {
    INFO("leaves " << n);
    staged(SLB::Interlocked_pair_2<K>(SLB::generate_leaves_2<K>(n)), 4, never, left);
  }
  // in the planner: the snail's plan made of cells but for what the peels and path peeling took
  DP::Upper_bound_options<K> o;
  o.grouping = DP::Grouping::paths;
  o.path_seconds = 1e10;
  o.max_path_pieces = 0;
  const auto planned = DP::upper_bound_2(snail, o);
  CHECK(planned.verification.valid);
  CHECK(planned.grouping == DP::Grouping::paths);
  CHECK(planned.cell_regions > 20);
  CHECK(planned.components() == 0);
  CHECK(planned.pieces() < 200);
}

namespace {

// A cup (a pocket open upwards) whose edges are cut into steps of 1/4, every other point pushed
// 1/50 off the edge (alternately out and in): 720 vertices, wiggles far smaller than the pocket
CGAL::Polygon_2<K> wavy_cup()
{
  const std::vector<std::pair<int, int>> corners{{0, 0}, {40, 0}, {40, 30}, {30, 30}, {30, 10}, {10, 10}, {10, 30}, {0, 30}};
  CGAL::Polygon_2<K> a;
  for(std::size_t k = 0; k < corners.size(); ++k) {
    const auto [x0, y0] = corners[k];
    const auto [x1, y1] = corners[(k + 1) % corners.size()];
    const int steps = 4 * (std::abs(x1 - x0) + std::abs(y1 - y0));
    const FT dx = FT(x1 - x0) / steps, dy = FT(y1 - y0) / steps;
    const FT len = FT(std::abs(x1 - x0) + std::abs(y1 - y0));
    const Vector normal(FT(y1 - y0) / len / 50, -FT(x1 - x0) / len / 50); // outward (A counter-clockwise)
    for(int s = 0; s < steps; ++s) {
      const Point p(FT(x0) + dx * s, FT(y0) + dy * s);
      a.push_back(s % 2 == 0 ? p : p + (s % 4 == 1 ? normal : -normal));
    }
  }
  return a;
}

bool contains(const CGAL::Polygon_2<K>& outer, const CGAL::Polygon_2<K>& inner)
{
  CGAL::Polygon_set_2<K> d(inner);
  d.difference(CGAL::Polygon_set_2<K>(outer));
  return d.is_empty();
}

} // namespace

TEST_CASE("outer simplification: simple, contains the polygon, fewer vertices, keeps what it is told; bad input", "[upper][simplify]")
{
  const CGAL::Polygon_2<K> cup = wavy_cup();
  REQUIRE(cup.size() == 720);
  REQUIRE(cup.is_simple());
  REQUIRE(cup.orientation() == CGAL::COUNTERCLOCKWISE);
  const CGAL::Polygon_2<K> s = DP::outer_simplification_2(cup, FT(1) / 10);
  CHECK(s.is_simple());
  CHECK(s.orientation() == CGAL::COUNTERCLOCKWISE);
  CHECK(contains(s, cup));
  CHECK(s.size() < 40); // the wiggles (1/25 deep) go, the cup's 8 corners need a few more
  CHECK(s.area() < cup.area() + FT(8)); // a band of a few 1/50 around a boundary of 180
  // the pocket stays a pocket: its middle is outside
  CHECK(s.bounded_side(Point(20, 20)) == CGAL::ON_UNBOUNDED_SIDE);
  // clockwise input: the same polygon, counter-clockwise
  CGAL::Polygon_2<K> cw = cup;
  cw.reverse_orientation();
  const CGAL::Polygon_2<K> s2 = DP::outer_simplification_2(cw, FT(1) / 10);
  CHECK(s2.orientation() == CGAL::COUNTERCLOCKWISE);
  CHECK(contains(s2, cup));
  // a tolerance of 0: nothing changes; one too small for any wiggle: only the collinear
  // vertices go (between a point pushed out and one pushed in), the area stays
  CHECK(DP::outer_simplification_2(cup, FT(0)).size() == cup.size());
  const CGAL::Polygon_2<K> collinear = DP::outer_simplification_2(cup, FT(1) / 10000);
  CHECK(collinear.size() < cup.size());
  CHECK(collinear.size() > cup.size() / 2);
  CHECK(collinear.area() == cup.area());
  // at most `max_vertices` steps taken down to
  CHECK(DP::outer_simplification_2(cup, FT(1) / 10, 300).size() == 300);
  // kept vertices stay, at their places: those of the pocket's floor
  std::vector<char> keep(cup.size(), 0);
  std::vector<Point> kept;
  for(std::size_t i = 0; i < cup.size(); ++i)
    if(cup[i].y() < FT(10) + FT(1) / 10 && cup[i].y() > FT(10) - FT(1) / 10 && cup[i].x() > FT(11) && cup[i].x() < FT(29)) {
      keep[i] = 1;
      kept.push_back(cup[i]);
    }
  REQUIRE(kept.size() > 50);
  const CGAL::Polygon_2<K> s3 = DP::outer_simplification_2(cup, FT(1) / 10, 0, keep);
  CHECK(contains(s3, cup));
  CHECK(s3.is_simple());
  for(const Point& q : kept) CHECK(std::find(s3.vertices_begin(), s3.vertices_end(), q) != s3.vertices_end());
  // random polygons: simple and containing, whatever the tolerance
  std::mt19937 rng(7);
  for(int k = 0; k < 40; ++k) {
    const auto pair = divsep_test::random_pair<K>(divsep_test::random_star(rng, 10 + 3 * k));
    if(!pair) continue;
    for(const FT& tol : {FT(1) / 4, FT(2), FT(8)}) {
      const CGAL::Polygon_2<K> r = DP::outer_simplification_2(pair->atomic(), tol);
      INFO("star " << k << " tolerance " << tol);
      CHECK(r.is_simple());
      CHECK(contains(r, pair->atomic()));
      CHECK(r.size() <= pair->atomic().size());
    }
  }
  // bad input
  CGAL::Polygon_2<K> bow;
  for(const Point& q : {Point(0, 0), Point(2, 2), Point(2, 0), Point(0, 2)}) bow.push_back(q);
  CHECK_THROWS_AS(DP::outer_simplification_2(bow, FT(1)), SLB::Invalid_input);
  CHECK_THROWS_AS(DP::outer_simplification_2(CGAL::Polygon_2<K>(), FT(1)), SLB::Invalid_input);
  CHECK_THROWS_AS(DP::outer_simplification_2(cup, FT(-1)), SLB::Invalid_input);
  CHECK_THROWS_AS(DP::outer_simplification_2(cup, FT(1), 0, std::vector<char>(3, 0)), SLB::Invalid_input);
}

TEST_CASE("planning among the simplified A: verified against A itself, the slivers placed, the count direct", "[upper][simplify]")
{
  auto check = [](const SLB::Interlocked_pair_2<K>& pair, DP::Upper_bound_options<K> o) {
    o.verify = false;
    const DP::Upper_bound_2<K> ub = DP::upper_bound_2(pair, o);
    const DP::Plan_verdict v = DP::verify_plan_2(ub.plan);
    INFO("verifier: " << v.problem);
    REQUIRE(v.valid);
    CHECK(DP::is_plan_for(ub.plan, pair)); // A itself, B itself
    CHECK(ub.plan.box == DP::planning_box_2(pair, o.margin));
    CHECK(direct_pieces(ub.plan) == ub.pieces());
    CHECK(ub.slivers_carried <= ub.sliver_triangles);
    return ub;
  };
  const SLB::Interlocked_pair_2<K> cup(wavy_cup());
  DP::Upper_bound_options<K> o;
  o.grouping = DP::Grouping::peel;
  o.simplify_tolerance = 0.002; // (of a box side over 40: more than the wiggles are deep, 1/25)
  const DP::Upper_bound_2<K> ub = check(cup, o);
  CHECK(ub.simplified_vertices > 0);
  CHECK(ub.simplified_vertices < 40);
  CHECK(ub.sliver_triangles > 0);
  CHECK(ub.slivers_carried > 0);
  // off: A itself (too many vertices for this test's time: only that nothing is simplified is asked)
  o.simplify_above = 0;
  o.deadline = std::chrono::steady_clock::now();
  try {
    const DP::Upper_bound_2<K> plain = DP::upper_bound_2(cup, o);
    CHECK(plain.simplified_vertices == 0);
  } catch(const DP::Time_limit_reached&) {
  }
  // on the bundled shapes, simplified although small, every grouping
  for(const char* name : {"mammoth", "spiral", "cavity"}) {
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    for(DP::Grouping g : {DP::Grouping::none, DP::Grouping::peel, DP::Grouping::paths, DP::Grouping::best}) {
      DP::Upper_bound_options<K> s;
      s.simplify_above = 3;
      s.simplify_tolerance = 0.01;
      s.grouping = g;
      s.path_seconds = 2;
      INFO(name << " " << DP::to_string(g));
      check(pair, s);
    }
  }
  // seeded random polygons
  std::mt19937 rng(11);
  for(int k = 0; k < 20; ++k) {
    const auto pair = divsep_test::random_pair<K>(divsep_test::random_star(rng, 12 + k));
    if(!pair) continue;
    DP::Upper_bound_options<K> s;
    s.simplify_above = 3;
    s.simplify_tolerance = 0.02;
    s.grouping = DP::Grouping::peel;
    INFO("star " << k);
    check(*pair, s);
  }
}
