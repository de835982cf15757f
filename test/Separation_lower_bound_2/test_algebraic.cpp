// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the linear-algebraic lower bound (paper Section II-B): the twist rows against the
// paper's Fig. 5 and against the reference predicate, and the cross-check of three candidate
// generators that share no code (the graphical line walk in the plane, the cone arrangement
// on the sphere, the paper's null spaces of row pairs): identical maximal families.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/IO/lower_bound_io.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <catch2/catch.hpp>

#include "../support/lower_bound_support.h"

#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_2 Point;
typedef K::Vector_2 Vector;
typedef K::Vector_3 Vector3;
namespace SLB = CGAL::Separation_lower_bound_2;
typedef SLB::Interlocked_pair_2<K> Pair;
using namespace divsep_test;

namespace {

// The paper prints its rows (a, b, c) for "the configuration (x, y, theta) of the atomic
// shape"; ours are (n.x, n.y, cross(p, n)) for the motion of B. The two agree on A and C
// exactly when c = -cross(p, n): the paper's theta turns the other way (equivalently, its
// rows are ours for the twist (vx, vy, -w)).
Vector3 paper_form(const Vector3& m) { return Vector3(m.x(), m.y(), -m.z()); }

bool proportional(const Vector3& a, const Vector3& b) { return CGAL::cross_product(a, b) == CGAL::NULL_VECTOR; }

struct Families
{
  SLB::Maximal_family_2<K> lines, cones, pairs;
  std::size_t cone_vertices = 0, circles = 0, normal_lines = 0;
};

Families families(const std::vector<SLB::Contact_point_2<K>>& contacts, bool with_pairs = true)
{
  Families f;
  SLB::Normal_line_walk_2<K> walk(contacts);
  f.lines = SLB::maximal_family<K>(contacts.size(), [&](auto g) { walk.for_each_candidate(g); });
  f.normal_lines = walk.number_of_lines();
  SLB::Twist_cone_arrangement_2<K> cones(contacts);
  f.cones = SLB::maximal_family<K>(contacts.size(), [&](auto g) { cones.for_each_candidate(g); });
  f.cone_vertices = cones.number_of_vertices();
  f.circles = cones.number_of_circles();
  if(with_pairs) f.pairs = SLB::maximal_family<K>(contacts.size(), [&](auto g) { SLB::for_each_null_space_candidate(contacts, g); });
  return f;
}

// The three generators give the same maximal sets, and every set is the exact feasible set of
// its motion under the reference predicate.
void check_methods_agree(const std::vector<SLB::Contact_point_2<K>>& contacts, bool with_pairs = true)
{
  const Families f = families(contacts, with_pairs);
  CHECK(f.circles == f.normal_lines);
  CHECK(as_id_sets(f.cones.sets) == as_id_sets(f.lines.sets));
  if(with_pairs) CHECK(as_id_sets(f.pairs.sets) == as_id_sets(f.cones.sets));
  for(std::size_t i = 0; i < f.cones.sets.size(); ++i)
    for(std::size_t c = 0; c < contacts.size(); ++c) REQUIRE(f.cones.sets[i][c] == SLB::is_feasible(contacts[c], f.cones.motions[i]));
}

void check_methods_agree(const Pair& pair, SLB::Vertex_model model, std::size_t k, bool with_pairs = true)
{
  check_methods_agree(SLB::sample_contact_points(pair, k, model), with_pairs);
}

SLB::Lower_bound_2<K> bound(const Pair& p, SLB::Candidate_engine engine, SLB::Vertex_model model = SLB::Vertex_model::strong)
{
  SLB::Lower_bound_options o;
  o.engine = engine;
  o.vertex_model = model;
  return checked_lower_bound(p, o);
}

SLB::Contact_point_2<K> contact(const Point& p, SLB::Contact_kind kind, std::vector<Vector> normals)
{
  return SLB::Contact_point_2<K>{0, p, kind, std::move(normals), 0, std::nullopt};
}

Pair bundled(const std::string& name)
{
  return SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
}

} // namespace

// ---------------------------------------------------------------------------------------------
TEST_CASE("twist rows: the paper's Fig. 5 constraints", "[algebraic][rows]")
{
  // A = (-1, 0) is a concave vertex with two constraints, C = (0, -2) an edge point
  const Point A(-1, 0), C(0, -2);
  CHECK(paper_form(SLB::twist_row<K>(A, Vector(-3, 1))) == Vector3(-3, 1, 1)); // -3x' + y' + theta' >= 0
  CHECK(paper_form(SLB::twist_row<K>(A, Vector(-1, 1))) == Vector3(-1, 1, 1)); // -x' + y' + theta' >= 0
  CHECK(paper_form(SLB::twist_row<K>(C, Vector(0, 1))) == Vector3(0, 1, 0));   // y' >= 0
  // With the printed sign of theta our convention differs from the paper's: A's rows are not ours.
  CHECK(SLB::twist_row<K>(A, Vector(-3, 1)) == Vector3(-3, 1, -1));
  // B = (1, 4/3): the printed row 5x' + 3y' + 2 theta' >= 0 does not follow from the printed
  // point. Its normal is along (5, 3); at (1, 4/3) the row is (5, 3, 11/3) ~ (15, 9, 11),
  // proportional to neither (5, 3, 2) nor (5, 3, -2) (no choice of the sense of theta fixes
  // it, and A's two rows force the reference point of the Jacobian to be the origin). The
  // printed row is exactly the one of B = (1, 1) on a normal (5, 3), so we read the y
  // coordinate 4/3 as a typo for 1 (or the coefficient 2 as one for 11/3).
  const Point B(1, FT(4) / FT(3));
  const Vector3 at_B = paper_form(SLB::twist_row<K>(B, Vector(5, 3)));
  CHECK(at_B == Vector3(5, 3, FT(11) / FT(3)));
  CHECK(proportional(at_B, Vector3(15, 9, 11)));
  CHECK_FALSE(proportional(at_B, Vector3(5, 3, 2)));
  CHECK_FALSE(proportional(SLB::twist_row<K>(B, Vector(5, 3)), Vector3(5, 3, 2)));
  CHECK(paper_form(SLB::twist_row<K>(Point(1, 1), Vector(5, 3))) == Vector3(5, 3, 2));

  // The feasible twists of Fig. 5: A (concave) needs both rows, C one; the cone arrangement
  // and the null-space enumeration find the same maximal sets.
  std::vector<SLB::Contact_point_2<K>> fig5{contact(A, SLB::Contact_kind::concave, {Vector(-3, 1), Vector(-1, 1)}),
                                            contact(B, SLB::Contact_kind::edge, {Vector(5, 3)}),
                                            contact(C, SLB::Contact_kind::edge, {Vector(0, 1)})};
  for(std::size_t i = 0; i < fig5.size(); ++i) fig5[i].id = i;
  check_methods_agree(fig5);
  // with only three contacts nothing is interlocked: one twist frees all of them
  const auto f = families(fig5);
  REQUIRE(f.cones.sets.size() == 1);
  CHECK(f.cones.sets[0].count() == 3);
}

TEST_CASE("twist rows: m . twist_of(motion) has the sign of the reference predicate", "[algebraic][rows]")
{
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> coord(-9, 9);
  for(int trial = 0; trial < 2000; ++trial) {
    const Point p(coord(rng), coord(rng));
    Vector n(coord(rng), coord(rng));
    if(n == CGAL::NULL_VECTOR) n = Vector(1, 0);
    SLB::Motion_2<K> m = trial % 4 == 3 ? SLB::Motion_2<K>::translation(Vector(coord(rng), coord(rng)))
                                        : SLB::Motion_2<K>::rotation(Point(FT(coord(rng)) / 3, coord(rng)), trial % 2 ? 1 : -1);
    if(!m.is_rotation() && m.direction == CGAL::NULL_VECTOR) m.direction = Vector(0, 1);
    const Vector3 u = SLB::twist_of(m);
    INFO("trial " << trial);
    CHECK(static_cast<int>(CGAL::sign(SLB::twist_row<K>(p, n) * u)) == SLB::constraint_sign<K>(p, n, m));
    // the round trip motion -> twist -> motion, and a positive factor changes nothing
    const SLB::Motion_2<K> back = SLB::motion_of_twist<K>(u * FT(7) / FT(2));
    CHECK(back.type == m.type);
    if(m.is_rotation()) {
      CHECK(back.center == m.center);
      CHECK(back.sign == m.sign);
    } else {
      CHECK(CGAL::cross_product(Vector3(back.direction.x(), back.direction.y(), 0), u) == CGAL::NULL_VECTOR);
      CHECK(back.direction * m.direction > 0);
    }
  }
  // bad input: the zero twist is no motion
  CHECK_THROWS_AS(SLB::motion_of_twist<K>(Vector3(0, 0, 0)), SLB::Invalid_input);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("graphical = cone arrangement = null spaces on the bundled shapes", "[algebraic][cross-check]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    const Pair p = bundled(name);
    for(auto model : {SLB::Vertex_model::strong, SLB::Vertex_model::paper, SLB::Vertex_model::split})
      check_methods_agree(p, model, 3, std::string(name) != "mammoth" || model == SLB::Vertex_model::strong);
  }
  check_methods_agree(bundled("cavity"), SLB::Vertex_model::strong, 5);
}

TEST_CASE("graphical = cone arrangement = null spaces on the real outlines", "[algebraic][cross-check]")
{
  // the pairwise enumeration is quadratic: on these only the two arrangements are compared
  for(const char* name : {"real/croatia", "real/greece", "real/japan_honshu"}) {
    INFO(name);
    std::optional<Pair> p;
    try {
      p.emplace(bundled(name));
    } catch(const SLB::Invalid_input& e) {
      FAIL(name << ": " << e.what());
    }
    check_methods_agree(*p, SLB::Vertex_model::strong, 3, false);
  }
}

TEST_CASE("graphical = cone arrangement = null spaces on leaves 3..8", "[algebraic][cross-check]")
{
  for(int n = 3; n <= 8; ++n) {
    INFO("leaves " << n);
    const Pair p(SLB::generate_leaves_2<K>(n));
    // (the quadratic null-space enumeration only up to 6 notches, to keep the test short)
    check_methods_agree(p, n % 2 ? SLB::Vertex_model::paper : SLB::Vertex_model::strong, 3, n <= 6);
    // the algebraic bound is the graphical one, and Theorem 3's n holds
    const auto alg = bound(p, SLB::Candidate_engine::cone_arrangement);
    CHECK(alg.method == "algebraic");
    CHECK(alg.lower_bound >= static_cast<std::size_t>(n));
    CHECK(alg.lower_bound == bound(p, SLB::Candidate_engine::line_walk).lower_bound);
  }
}

TEST_CASE("graphical = cone arrangement = null spaces on 216 seeded random polygons", "[algebraic][cross-check]")
{
  std::mt19937 rng(20261215);
  int tested = 0, rectilinear = 0;
  for(int i = 0; i < 216; ++i) {
    const bool histogram = i % 3 == 2;
    const std::string wkt = histogram ? random_histogram(rng, 2 + i % 5) : random_star(rng, 4 + i % 7);
    INFO(wkt);
    const std::optional<Pair> p = random_pair<K>(wkt);
    if(!p) continue; // rounding made the star polygon degenerate: skip it
    const SLB::Vertex_model model = i % 5 == 4 ? SLB::Vertex_model::split : (i % 2 ? SLB::Vertex_model::paper : SLB::Vertex_model::strong);
    check_methods_agree(*p, model, 2 + i % 2);
    ++tested;
    rectilinear += histogram;
  }
  CHECK(tested >= 200);
  CHECK(rectilinear == 72);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("degenerate cones: circles through the poles, on the identification meridian, one direction", "[algebraic][degenerate]")
{
  // A square centred at the origin: with K = 3 the normal lines at the edge midpoints pass
  // through the origin, i.e. their great circles pass through both poles (w axis).
  const Pair square = SLB::read_interlocked_pair_wkt<K>("POLYGON((-1 -1, 1 -1, 1 1, -1 1, -1 -1))");
  check_methods_agree(square, SLB::Vertex_model::strong, 3);
  check_methods_agree(square, SLB::Vertex_model::paper, 5);
  // the origin at a concave vertex and on edges: many circles through the poles; centres on
  // the y axis are twists with vy = 0, on the traits' identification meridian when vx < 0
  const Pair notch = SLB::read_interlocked_pair_wkt<K>("POLYGON((-3 -2, 3 -2, 3 2, 0 0, -3 2, -3 -2))");
  for(auto model : {SLB::Vertex_model::strong, SLB::Vertex_model::paper, SLB::Vertex_model::split})
    check_methods_agree(notch, model, 3);
  const Pair comb = SLB::read_interlocked_pair_wkt<K>(
    "POLYGON((0 0, 2 0, 4 0, 7 0, 7 3, 6 3, 6 1, 5 1, 5 3, 4 3, 4 1, 3 1, 3 3, 2 3, 2 1, 1 1, 1 3, 0 3))");
  check_methods_agree(comb, SLB::Vertex_model::strong, 3);
  // B along one edge only: every normal is vertical, the circles all meet at the two
  // translations along the edge, and one translation frees everything
  const Pair slab = SLB::read_interlocked_pair_wkt<K>("MULTIPOLYGON(((0 0,4 0,4 2,0 2,0 0)),((-1 -3,5 -3,5 0,-1 0,-1 -3)))");
  check_methods_agree(slab, SLB::Vertex_model::strong, 5);
  const auto r = bound(slab, SLB::Candidate_engine::cone_arrangement);
  CHECK(r.lower_bound == 1);
  REQUIRE(r.cover.cover.size() == 1);
  CHECK_FALSE(r.maximal_motions[r.cover.cover[0]].is_rotation());
  // a single contact point: one circle, no crossing at all
  std::vector<SLB::Contact_point_2<K>> one{contact(Point(2, 5), SLB::Contact_kind::edge, {Vector(0, 1)})};
  check_methods_agree(one);
  const auto f = families(one);
  CHECK(f.circles == 1);
  CHECK(f.cone_vertices >= 2);
  // huge and tiny coordinates: the same cones, exactly
  const auto base = bound(comb, SLB::Candidate_engine::cone_arrangement);
  CGAL::Polygon_2<K> moved;
  const FT s = SLB::parse_exact_number<FT>("1e-9"), t = SLB::parse_exact_number<FT>("1e9");
  for(const Point& v : comb.atomic().vertices()) moved.push_back(Point(v.x() * s + t, v.y() * s - t));
  const auto far = bound(Pair(moved), SLB::Candidate_engine::cone_arrangement);
  CHECK(far.lower_bound == base.lower_bound);
  CHECK(far.maximal_sets.size() == base.maximal_sets.size());
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("algebraic lower bound: both engines, certificates, the split vertex model", "[algebraic][lower-bound]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch"}) {
    INFO(name);
    const Pair p = bundled(name);
    const auto graphical = bound(p, SLB::Candidate_engine::line_walk);
    const auto cones = bound(p, SLB::Candidate_engine::cone_arrangement);
    const auto pairs = bound(p, SLB::Candidate_engine::null_space);
    CHECK(graphical.method == "graphical");
    CHECK(cones.method == "algebraic");
    CHECK(pairs.method == "algebraic");
    CHECK(cones.lower_bound == graphical.lower_bound);
    CHECK(pairs.lower_bound == graphical.lower_bound);
    CHECK(cones.maximal_sets.size() == graphical.maximal_sets.size());
    CHECK(cones.lines == graphical.lines);
    // the sphere has every rotation centre twice (both senses) and the translations besides
    CHECK(cones.arrangement_vertices >= 2 * graphical.arrangement_vertices);
    // split is weaker than strong: concave points may be freed by two different pieces
    const auto split = bound(p, SLB::Candidate_engine::cone_arrangement, SLB::Vertex_model::split);
    CHECK(split.lower_bound <= cones.lower_bound);
    CHECK(split.contacts.size() >= cones.contacts.size());
    for(const auto& c : split.contacts) CHECK(c.kind != SLB::Contact_kind::concave);
  }
  // the four-notch shape (Fig. 6(a)) needs 4 by either method (Theorem 3's construction)
  CHECK(bound(bundled("four_notch"), SLB::Candidate_engine::cone_arrangement).lower_bound >= 4);
}

TEST_CASE("algebraic lower bound: the checker rejects a tampered twist certificate", "[algebraic][certificate]")
{
  auto r = bound(bundled("cavity"), SLB::Candidate_engine::cone_arrangement);
  REQUIRE(SLB::verify_lower_bound_2(r).valid);
  // the motion of a set replaced by the opposite twist: its set is no longer its feasible set
  const std::size_t s = r.cover.cover[0];
  r.maximal_motions[s] = SLB::motion_of_twist<K>(-SLB::twist_of(r.maximal_motions[s]));
  CHECK_FALSE(SLB::verify_lower_bound_2(r).valid);
}

TEST_CASE("algebraic lower bound: JSON names the method and gives every twist; the sphere figure", "[algebraic][json]")
{
  const Pair p = bundled("cavity");
  const auto r = bound(p, SLB::Candidate_engine::cone_arrangement);
  std::ostringstream json;
  SLB::write_lower_bound_json(json, r, true);
  CHECK_THAT(json.str(), Catch::Contains("\"method\": \"algebraic\""));
  CHECK_THAT(json.str(), Catch::Contains("\"engine\": \"cones\""));
  CHECK_THAT(json.str(), Catch::Contains("\"twist\":["));
  std::ostringstream svg;
  SLB::write_sphere_svg(svg, p, r, "cavity");
  CHECK_THAT(svg.str(), Catch::StartsWith("<?xml"));
  CHECK_THAT(svg.str(), Catch::Contains("great circles"));
}
