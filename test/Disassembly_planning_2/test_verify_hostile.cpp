// SPDX-License-Identifier: GPL-3.0-or-later
// The exact verifier against hostile plans: coordinates beyond the range of a double, moves far
// beyond the box, frames beyond 2^53, and seeded mutations of valid plans, whose validity an
// independent slow check (test/support/independent_plan_check.h) decides. Built with
// AddressSanitizer and UndefinedBehaviorSanitizer where the compiler has them.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2/IO/plan_io.h>
#include <CGAL/Disassembly_planning_2/verify_plan_2.h>

#include <catch2/catch.hpp>

#include "../support/plan_verdict.h"

#include "../support/independent_plan_check.h"

#include <cstdint>
#include <fstream>
#include <random>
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
typedef divsep_test::Independent_plan_check<K> Slow;

namespace {

Plan plan_from(const std::string& json)
{
  std::istringstream in(json);
  return DP::read_plan_json<K>(in);
}

Plan plan_file(const std::string& name) { return DP::read_plan_json_file<K>(std::string(DIVSEP_TEST_DATA) + "/plans/" + name); }

CGAL::Polygon_2<K> scaled(const CGAL::Polygon_2<K>& p, const FT& s)
{
  CGAL::Polygon_2<K> q;
  for(const Point& v : p.vertices()) q.push_back(Point(v.x() * s, v.y() * s));
  return q;
}

// the plan with every coordinate multiplied by s > 0 (exactly): the verdict cannot change
Plan scaled(const Plan& p, const FT& s)
{
  Plan q;
  q.atomic = scaled(p.atomic, s);
  q.divisible = CGAL::Polygon_with_holes_2<K>(scaled(p.divisible.outer_boundary(), s));
  for(auto h = p.divisible.holes_begin(); h != p.divisible.holes_end(); ++h) q.divisible.add_hole(scaled(*h, s));
  q.box = CGAL::Iso_rectangle_2<K>(Point(p.box.xmin() * s, p.box.ymin() * s), Point(p.box.xmax() * s, p.box.ymax() * s));
  for(const auto& piece : p.pieces) {
    DP::Piece_2<K> r{piece.id, {}};
    for(const auto& part : piece.parts) r.parts.push_back(scaled(part, s));
    q.pieces.push_back(r);
  }
  for(const auto& m : p.moves) q.moves.push_back({m.piece, m.translation * s});
  return q;
}

FT power_of_ten(int e)
{
  FT r = 1;
  for(int i = 0; i < e; ++i) r *= 10;
  return r;
}

} // namespace

using divsep_test::problem;

TEST_CASE("hostile plans: coordinates beyond a double, moves far beyond the box", "[verify][hostile]")
{
  // a box corner at 1e400 (once a SIGFPE in GMP): no pieces, so B is not tiled
  CHECK_THAT(problem(plan_from(R"({"format":"divsep-plan-1","atomic":[[0,0],[1,1],[0,1]],"divisible":{"outer":[[0,-1],[1,1],[0,0]]},"box":[[-1,-1],[2,1e400]],"pieces":[],"moves":[]})")),
             Catch::Contains("do not tile B"));
  // a move by 1e30 (once a float-to-integer overflow): the square slides along A's lower edge
  // and out to the right, a valid plan; the same by 1e400, and downwards by -1e400
  const std::string square_under_triangle =
    R"({"format":"divsep-plan-1","atomic":[[0,0],[1,0],[0,1]],"divisible":{"outer":[[0,-1],[1,-1],[1,0],[0,0]]},"box":[[-1,-1],[2,2]],"pieces":[{"id":0,"parts":[[[0,-1],[1,-1],[1,0],[0,0]]]}],"moves":[{"piece":0,"translation":)";
  for(const char* t : {"[1e30,0]", "[\"1e400\",0]", "[0,\"-1e400\"]", "[\"-1e400\",\"-1e-400\"]"}) {
    INFO(t);
    const Plan p = plan_from(square_under_triangle + t + "}]}");
    CHECK(problem(p) == "");
    CHECK(Slow::valid(p));
  }
  // upwards by 1e400: through A
  CHECK_THAT(problem(plan_from(square_under_triangle + "[0,\"1e400\"]}]}")), Catch::Contains("sweeps through A"));
  // a part with a vertex at 1e400: outside B
  CHECK_THAT(problem(plan_from(R"({"format":"divsep-plan-1","atomic":[[0,0],[1,0],[0,1]],"divisible":{"outer":[[0,-1],[1,-1],[1,0],[0,0]]},"box":[[-1,-1],[2,2]],"pieces":[{"id":0,"parts":[[[0,-1],["1e400",-1],[1,0],[0,0]]]}],"moves":[{"piece":0,"translation":[0,-5]}]})")),
             Catch::Contains("not inside B"));
  // B cut at a height of -1e-400: two valid pieces
  const Plan thin = plan_from(R"({"format":"divsep-plan-1","atomic":[[0,0],[1,0],[0,1]],"divisible":{"outer":[[0,-1],[1,-1],[1,0],[0,0]]},"box":[[-1,-1],[2,2]],"pieces":[{"id":0,"parts":[[[0,-1],[1,-1],[1,"-1e-400"],[0,0]]]},{"id":1,"parts":[[[1,"-1e-400"],[1,0],[0,0]]]}],"moves":[{"piece":0,"translation":[0,-5]},{"piece":1,"translation":[0,-5]}]})");
  CHECK(problem(thin) == "");
  CHECK(Slow::valid(thin));
  // the other order: the thin piece sweeps through the other one
  Plan thin_swapped = thin;
  std::swap(thin_swapped.moves[0], thin_swapped.moves[1]);
  CHECK_THAT(problem(thin_swapped), Catch::Contains("sweeps through piece 0"));
  // everything at the scale of 1e400
  const Plan huge = plan_from(R"({"format":"divsep-plan-1","atomic":[[0,0],["1e400",0],[0,"1e400"]],"divisible":{"outer":[[0,-1],["1e400",-1],["1e400",0],[0,0]]},"box":[["-1e400","-1e400"],["2e400","2e400"]],"pieces":[{"id":0,"parts":[[[0,-1],["1e400",-1],["1e400",0],[0,0]]]}],"moves":[{"piece":0,"translation":[0,"-3e400"]}]})");
  CHECK(problem(huge) == "");
  CHECK(Slow::valid(huge));
}

TEST_CASE("hostile plans: B's extreme coordinate on the box beyond 2^53", "[verify][hostile]")
{
  // the bundled cavity's plan, whose B reaches the box's sides, scaled by 8e14 and 9e14 (B's
  // extremes then beyond 2^53) and by 9e13 (the control, 10x smaller); each is valid, as the
  // unscaled plan is, and scaling it back down by the exact power of ten keeps it valid
  const Plan cavity = plan_file("cavity_plan.json");
  REQUIRE(problem(cavity) == "");
  REQUIRE(Slow::valid(cavity));
  for(const auto& [digit, e] : std::vector<std::pair<int, int>>{{8, 14}, {9, 14}, {9, 13}, {9, 20}}) {
    INFO(digit << "e" << e);
    const Plan big = scaled(cavity, FT(digit) * power_of_ten(e));
    CHECK(problem(big) == "");
    CHECK(problem(scaled(big, FT(1) / power_of_ten(e))) == "");
  }
  // and at that scale an invalid plan stays invalid: without its last move a piece stays
  Plan wrong = scaled(cavity, FT(9) * power_of_ten(14));
  wrong.moves.pop_back();
  CHECK_FALSE(Slow::valid(wrong));
  CHECK_THAT(problem(wrong), Catch::Contains("never leaves the box"));
}

TEST_CASE("hostile plans: seeded mutations of valid plans, judged by an independent check", "[verify][hostile][mutation]")
{
  std::mt19937 rng(20261218);
  auto below = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  std::size_t invalid = 0, still_valid = 0;
  for(const char* name : {"cavity_plan.json", "dumbbell_plan.json", "four_notch_plan.json", "spiral_plan.json"}) {
    const Plan base = plan_file(name);
    REQUIRE(Slow::valid(base));
    REQUIRE(problem(base) == "");
    for(int trial = 0; trial < 10; ++trial) {
      Plan p = base;
      const int kind = trial % 5;
      std::string what;
      if(kind == 0) { // move a vertex of a part by a small exact offset
        auto& piece = p.pieces[below(p.pieces.size())];
        auto& part = piece.parts[below(piece.parts.size())];
        const std::size_t v = below(part.size());
        const FT eps = FT(1) / FT(1 << (4 + below(16)));
        const int dx = static_cast<int>(below(3)) - 1, dy = dx == 0 ? (below(2) ? 1 : -1) : static_cast<int>(below(3)) - 1;
        CGAL::Polygon_2<K> moved;
        for(std::size_t k = 0; k < part.size(); ++k)
          moved.push_back(k == v ? part.vertex(static_cast<int>(k)) + Vector(eps * dx, eps * dy) : part.vertex(static_cast<int>(k)));
        part = moved;
        what = "vertex moved";
      } else if(kind == 1) { // reverse a move
        auto& m = p.moves[below(p.moves.size())];
        m.translation = -m.translation;
        what = "move reversed";
      } else if(kind == 2) { // drop a move
        p.moves.erase(p.moves.begin() + static_cast<std::ptrdiff_t>(below(p.moves.size())));
        what = "move dropped";
      } else if(kind == 3) { // swap two moves
        if(p.moves.size() < 2) continue;
        const std::size_t i = below(p.moves.size()), j = (i + 1 + below(p.moves.size() - 1)) % p.moves.size();
        std::swap(p.moves[i], p.moves[j]);
        what = "moves swapped";
      } else { // shift a whole piece by a tiny exact epsilon along an axis
        auto& piece = p.pieces[below(p.pieces.size())];
        const FT eps = FT(1) / FT(1 << 20);
        const Vector d = std::vector<Vector>{Vector(eps, 0), Vector(-eps, 0), Vector(0, eps), Vector(0, -eps)}[below(4)];
        for(auto& part : piece.parts) {
          CGAL::Polygon_2<K> moved;
          for(const Point& q : part.vertices()) moved.push_back(q + d);
          part = moved;
        }
        what = "piece shifted";
      }
      INFO(name << ", trial " << trial << ": " << what);
      const bool expected = Slow::valid(p);
      CHECK(DP::verify_plan_2(p).valid == expected);
      (expected ? still_valid : invalid) += 1;
    }
  }
  // the mutations must mostly break the plans, or the comparison proves little
  CHECK(invalid >= 20);
  INFO("still valid after mutation: " << still_valid);
}
