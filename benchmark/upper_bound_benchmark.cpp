// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of package 2 (the upper bound).
//
//   upper_bound_benchmark decomposition FILE...   the convex decomposition of box - A: triangles,
//                                                 cells after the Hertel-Mehlhorn merge, the grid
//                                                 width without and with the merge, seconds
//   upper_bound_benchmark plan FILE...            the planner (upper_bound_2) with its exact
//                                                 verification: polygons, grid widths, components,
//                                                 pieces, moves, seconds per stage, the paper's
//                                                 Table II next to it
//   upper_bound_benchmark grouping FILE...        pieces without grouping, with peeling, the best,
//                                                 our lower bound, the ratio, seconds
//   upper_bound_benchmark figure IN.wkt OUT.svg   the decomposition, the grid's transit squares
//   upper_bound_benchmark verify W H S [reversed] the exact plan verifier on a large synthetic plan:
//
// A = [0, W] x [0, 1] on a slab of ice B = [0, W] x [-H, 0], cut into W * H unit squares;
// row by row from the bottom, every square leaves downwards in S equal steps (W * H pieces,
// W * H * S moves; the plan is valid: neighbours only touch). With `reversed` the rows leave
// from the top, through the squares below them: the verifier must reject the first move.
// Prints one Markdown row with the verifier's seconds and verdict.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_2 Point;
namespace DP = CGAL::Disassembly_planning_2;

namespace {

CGAL::Polygon_2<K> rect(FT x0, FT y0, FT x1, FT y1)
{
  CGAL::Polygon_2<K> p;
  for(const Point& q : {Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)}) p.push_back(q);
  return p;
}

namespace SLB = CGAL::Separation_lower_bound_2;

int figure(const std::string& in, const std::string& out)
{
  const auto pair = SLB::read_interlocked_pair_wkt_file<K>(in);
  const auto box = DP::planning_box_2(pair);
  const auto d = DP::convex_decomposition_2(pair, box);
  const auto squares = DP::transit_squares_2(d, box);
  const auto grid = DP::grid_2<K>(d.cells.size(), squares);
  std::ofstream os(out);
  DP::write_decomposition_svg(os, pair, box, d, squares, grid ? &*grid : nullptr,
                              std::filesystem::path(in).filename().string() + ": convex decomposition and the grid's transit squares");
  std::printf("figure: %s\n", out.c_str());
  return os ? 0 : 1;
}

// One row per instance.
int decomposition(int argc, char** argv)
{
  for(int f = 2; f < argc; ++f) {
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(argv[f]);
    const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(pair);
    const auto t = std::chrono::steady_clock::now();
    const auto d = DP::convex_decomposition_2(pair, box);
    const auto g = DP::grid_2<K>(d.cells.size(), DP::transit_squares_2(d, box));
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    // the same without the merge: how much larger cells help the grid
    const auto dt = DP::convex_decomposition_2(pair, box, false);
    const auto gt = DP::grid_2<K>(dt.cells.size(), DP::transit_squares_2(dt, box));
    std::size_t full = 0;
    for(const auto& c : d.cells) full += c.full;
    const double side = CGAL::to_double(box.xmax() - box.xmin());
    std::printf("| %s | %zu | %zu | %zu | %zu | %zu | %.3g | %.3g | %.2f | %.3f |\n", std::filesystem::path(argv[f]).stem().string().c_str(),
                pair.atomic().size(), d.triangles, d.cells.size(), full, d.cells.size() - full,
                gt ? CGAL::to_double(gt->width) / side : 0.0, g ? CGAL::to_double(g->width) / side : 0.0,
                g && gt ? CGAL::to_double(g->width / gt->width) : 0.0, secs);
  }
  return 0;
}

// The paper's Table II for its shapes (our mammoth is the one with 64 edges): components of
// Algorithm 1, decomposition + planning seconds, pieces of Algorithm 2; "-" for other shapes.
struct Paper_row { const char *components, *seconds, *pieces; };

Paper_row paper_row(const std::string& name, std::size_t edges)
{
  if(name == "cavity") return {"144", "0.862 + 0.822", "6"};
  if(name == "spiral") return {"462", "0.786 + 1.500", "26"};
  if(name == "dumbbell") return {"269", "0.529 + 0.496", "8"};
  if(name == "mammoth" && edges == 64) return {"9954", "16.816 + 149.192", "61"};
  return {"-", "-", "-"};
}

// The planner (upper_bound_2, with its verification) on each instance: one row each, with the
// paper's Table II where it has the shape (components; decomposition + planning seconds).
int plan(int argc, char** argv)
{
  for(int f = 2; f < argc; ++f) {
    const std::string name = std::filesystem::path(argv[f]).stem().string();
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(argv[f]);
    DP::Upper_bound_options<K> none;
    none.grouping = DP::Grouping::none;
    const auto r = DP::upper_bound_2(pair, none);
    const auto [narrowest, widest] = r.width_range();
    std::size_t full = 0;
    for(const auto& c : r.decomposition.cells) full += c.full;
    const double side = CGAL::to_double(r.plan.box.xmax() - r.plan.box.xmin());
    const auto& s = r.timings;
    const double planning = s.transit_squares + s.grid + s.components + s.plan;
    const Paper_row row = paper_row(name, pair.atomic().size());
    const std::string paper = std::string(row.components) + " | " + row.seconds;
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    std::printf("| %s | %zu (%zu full) | %.3g - %.3g | %zu | %zu | %zu | %.3f | %.3f | %.3f | %.3f | %s | %s | %.0f |\n", name.c_str(),
                r.decomposition.cells.size(), full, CGAL::to_double(narrowest) / side, CGAL::to_double(widest) / side, r.components(),
                r.pieces(), r.moves(), s.decomposition, planning, s.verification, s.total, r.verification.valid ? "yes" : "NO", paper.c_str(),
                static_cast<double>(u.ru_maxrss) / 1024.0);
    std::fflush(stdout);
  }
  return 0;
}

// Grouping: pieces without grouping, with the paper's Algorithm 2 (grouped cells of the single
// grid + grid components for the rest), with peeling (regions + grouped cells + grid components),
// with path peeling (its own plan's count), the best, our exact lower bound (package 1, default options) and the ratio; the paper's
// Algorithm 2 pieces (Table II) where it has the shape. Every plan verified (upper_bound_2 does).
int grouping(int argc, char** argv)
{
  for(int f = 2; f < argc; ++f) {
    const std::string name = std::filesystem::path(argv[f]).stem().string();
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(argv[f]);
    DP::Upper_bound_options<K> o;
    o.grouping = DP::Grouping::none;
    const auto none = DP::upper_bound_2(pair, o);
    o.grouping = DP::Grouping::paper;
    std::string paper_text = "too fine";
    std::size_t best = none.pieces();
    double paper_s = 0;
    bool valid = none.verification.valid;
    try {
      const auto paper = DP::upper_bound_2(pair, o);
      paper_text = std::to_string(paper.pieces()) + " (" + std::to_string(paper.grid_groups) + " in " + std::to_string(paper.grid_rounds.size()) +
                   " rounds + " + std::to_string(paper.components()) + "; " + std::to_string(paper.merges) + " merged)";
      best = (std::min)(best, paper.pieces());
      paper_s = paper.timings.total;
      valid = valid && paper.verification.valid;
    } catch(const std::length_error&) {
    }
    o.grouping = DP::Grouping::peel;
    const auto peel = DP::upper_bound_2(pair, o);
    best = (std::min)(best, peel.pieces());
    valid = valid && peel.verification.valid;
    // path peeling: the `paths` plan's own count (upper_bound_2 keeps the `peel` plan if it has fewer)
    o.grouping = DP::Grouping::paths;
    const auto paths = DP::upper_bound_2(pair, o);
    valid = valid && paths.verification.valid;
    std::size_t path_pieces = 0;
    for(const auto& t : paths.tried)
      if(t.first == DP::Grouping::paths) path_pieces = t.second;
    std::string paths_text = path_pieces == 0 ? std::string("too fine") : std::to_string(path_pieces);
    if(paths.grouping == DP::Grouping::paths)
      paths_text += " (" + std::to_string(paths.peel_regions) + " + " + std::to_string(paths.path_regions) + " along paths + " + std::to_string(paths.cell_regions) + " cells + " +
                    std::to_string(paths.grid_groups) + " grouped + " + std::to_string(paths.components()) + "; " + std::to_string(paths.merges) + " merged)";
    if(paths.path_stopped || paths.cells_stopped) paths_text += ", stopped";
    if(path_pieces != 0) best = (std::min)(best, path_pieces);
    const auto lb = SLB::compute_lower_bound_2(pair);
    if(!SLB::verify_lower_bound_2(lb).valid) return 3;
    const std::string table = paper_row(name, pair.atomic().size()).pieces;
    std::printf("| %s | %zu | %s | %zu (%zu in %zu peels + %zu grouped + %zu; %zu merged) | %s | %zu | %s | %zu%s | %.2f | %.3f | %.3f | %.3f | %.3f | %s |\n", name.c_str(),
                none.pieces(), paper_text.c_str(), peel.pieces(), peel.peel_regions, peel.peels.size(), peel.grid_groups, peel.components(), peel.merges,
                paths_text.c_str(), best, table.c_str(), lb.lower_bound, lb.cover.optimal ? "" : " (proven)",
                static_cast<double>(best) / static_cast<double>(lb.lower_bound), none.timings.total, paper_s, peel.timings.total, paths.timings.total,
                valid ? "yes" : "NO");
    std::fflush(stdout);
  }
  return 0;
}

int verify(int argc, char** argv)
{
  const int w = std::stoi(argv[2]), h = std::stoi(argv[3]), steps = std::stoi(argv[4]);
  if(w < 1 || h < 1 || steps < 1) return 2;
  const auto t0 = std::chrono::steady_clock::now();
  DP::Plan_2<K> plan;
  plan.atomic = rect(0, 0, w, 1);
  plan.divisible = CGAL::Polygon_with_holes_2<K>(rect(0, -h, w, 0));
  plan.box = CGAL::Iso_rectangle_2<K>(Point(-1, -h - 1), Point(w + 1, 2));
  const bool reversed = argc > 5 && std::string(argv[5]) == "reversed";
  const K::Vector_2 step(0, FT(-(2 * h + 2)) / FT(steps)); // 2h + 2 in all: below the box from any row
  for(int r = 0; r < h; ++r)
    for(int i = 0; i < w; ++i) {
      const int j = reversed ? -1 - r : -h + r;
      const std::size_t id = plan.pieces.size();
      plan.pieces.push_back({id, {rect(i, j, i + 1, j + 1)}});
      for(int s = 0; s < steps; ++s) plan.moves.push_back({id, step});
    }
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const DP::Plan_verdict v = DP::verify_plan_2(plan);
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  std::printf("| %d x %d, %d steps%s | %zu | %zu | %.3f | %.3f | %s | %.0f |\n", w, h, steps, reversed ? ", reversed" : "", v.pieces, v.moves, build, v.timings.total,
              v.valid ? "yes" : ("NO: " + v.problem).c_str(), static_cast<double>(u.ru_maxrss) / 1024.0);
  return v.valid != reversed ? 0 : 1; // the expected verdict
}

} // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if(mode == "decomposition" && argc > 2) return decomposition(argc, argv);
  if(mode == "verify" && argc > 4) return verify(argc, argv);
  if(mode == "plan" && argc > 2) return plan(argc, argv);
  if(mode == "grouping" && argc > 2) return grouping(argc, argv);
  if(mode == "figure" && argc > 3) return figure(argv[2], argv[3]);
  std::fprintf(stderr, "usage: upper_bound_benchmark decomposition FILE... | plan FILE... | grouping FILE... | figure IN.wkt OUT.svg | verify W H S [reversed]\n");
  return 2;
}
