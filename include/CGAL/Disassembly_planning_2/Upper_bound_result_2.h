// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_RESULT_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_RESULT_2_H

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Grid_grouping_2.h>
#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/Time_limit_reached.h>
#include <CGAL/Disassembly_planning_2/Transit_square_2.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
How components are grouped into fewer pieces: `none` (the paper's Algorithm 1: one piece per
grid component), `paper` (the paper's Algorithm 2: grouped whole cells of the paper's grid,
`grid_grouping_2()` with `Grid_grouping_rule::paper`, Algorithm 1 for what is left), `peel`
(directional peeling first, then grouped grid cells with multi-step paths for what is left, then
Algorithm 1), `paths` (directional peeling, then path peeling (\ref secDPPathPeeling): big pieces
along escape paths of several moves, for at most `Upper_bound_options::path_seconds`, then cell
escapes (\ref secDPCellEscapes): the convex cells of what is left, halved until each has a way out
among A, one after another along those ways, for at most as long again, then as `peel` for what
is left; the `peel` plan is made too, from the same peels, and the one with fewer
pieces kept, `peel` on a tie), `best` (`none`, `paper`, `peel` and `paths`, the plan with the
fewest pieces).
*/
enum class Grouping { none, paper, peel, paths, best };

/// The name of the enumerator: `"none"`, `"paper"`, `"peel"`, `"paths"` or `"best"`.
inline const char* to_string(Grouping g)
{
  switch(g) {
    case Grouping::none: return "none";
    case Grouping::paper: return "paper";
    case Grouping::peel: return "peel";
    case Grouping::paths: return "paths";
    default: return "best";
  }
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
Options of `upper_bound_2()`.
*/
template <class K>
struct Upper_bound_options
{
  Grouping grouping = Grouping::best;  ///< see `Grouping`
  std::vector<typename K::Vector_2> peel_directions; ///< empty: `default_peel_directions()` of A
  /// Where the greedy peeling takes all of B (\ref secDPPeeling): it runs again from each of this
  /// many next best first peels (by the greedy's score), and a run that takes all of B in fewer
  /// pieces, before and after merging, is kept (a run is given up once it has made as many pieces
  /// as the one kept; the runs end at `deadline`, the one kept stands; 0: none).
  std::size_t peel_restarts = 8;
  typename K::FT margin = 0;           ///< of the box, see `planning_box_2()`
  bool merge = true;                   ///< merge the triangles into larger convex polygons (Hertel-Mehlhorn)
  std::size_t lattice = 0;             ///< Steiner points of a lattice of this many cells across the box in the convex decomposition (`convex_decomposition_2()`; 0: none)
  bool verify = true;                  ///< run `verify_plan_2()` on the plan before returning it
  std::size_t max_components = 400000;  ///< refuse a finer grid (each component takes a few KB)
  std::size_t max_moves = 1000000;     ///< refuse a grid plan that makes the plan's moves more than this many (the verification's time grows with them)
  std::size_t max_merge_pieces = 300;  ///< merge adjacent pieces (`merge_pieces_2()`) in plans of at most this many pieces (0: never)
  std::size_t max_grid_cells = 250000;  ///< grouped cells (`grid_grouping_2()`) only on grids of at most this many cells (each round scans them all)
  std::size_t max_path_pieces = 1000;  ///< with `Grouping::paths`: at most this many pieces made by path peeling (the rest: as `peel`)
  std::size_t path_probes = 64;        ///< with `Grouping::paths`: escape paths searched per round of probes (in the largest convex cells of what is left)
  /// With `Grouping::paths` (and `best`): path peeling ends after this many seconds (wall clock),
  /// keeping the pieces made so far (`Upper_bound_2::path_stopped`); what is left goes on as with
  /// `peel`. Where it ends, the plan depends on the machine's speed. 1e9 or more: no end but
  /// `max_path_pieces` and `deadline`.
  double path_seconds = 5;
  /// With `Grouping::paths` (and `best`): the path stage starts with the band paths beside the
  /// straight peels' narrow regions (at most 1/8 of the box side across their translation) among
  /// its candidates, and a first round of probes (\ref secDPPathPeeling). Off by default: it
  /// makes fewer pieces on some shapes, more on others.
  bool bands_beside_peels = false;
  /// With `Grouping::paths`: a convex cell without a way out among A is halved at most this many
  /// times in the cell escapes (\ref secDPCellEscapes); what has no way out then goes to the grid plan.
  std::size_t max_halvings = 4;
  /// An A of more than this many vertices is simplified first (\ref secDPSimplified): the plan is
  /// made among `outer_simplification_2()` of A, the slivers between the two carried along (0: never).
  std::size_t simplify_above = 400;
  /// The tolerance of that simplification, relative to the box side (at most this far from A's boundary).
  double simplify_tolerance = 0.001;
  /// Threads of the path peeling's candidate evaluations and probes (\ref secDPPathPeeling), of
  /// the merging, of the grid plan's components and the grouped cells' grids and rounds, and
  /// of the `best` grouping, which makes the `paper` plan beside the others (0, the default:
  /// `std::thread::hardware_concurrency()`; 1: all on the calling thread). The plan is the same
  /// for every number of threads, except where `path_seconds` or `deadline` end a stage.
  std::size_t threads = 0;
  std::size_t grid_candidates = static_cast<std::size_t>(-1); ///< motions into cleared cells evaluated per round of `grid_grouping_2()` (the most promising first; all by default)
  /*!
  The end of the whole computation, verification included. Every stage looks at the clock: the
  grid plan (between its stages and per convex polygon), the peeling (per peel), the path peeling
  (per candidate evaluated and per sum of a probe's translation space), the grouped
  cells (per round), the merging (per piece) and the verification (`verify_plan_2()`, per part
  and per move). The rounds of grouped cells and the merges simply end at it (the plan made so
  far is valid; `Upper_bound_2::truncated`). With `Grouping::best`, the other groupings run
  only on half of the time left once the plan without grouping is made (the rest is for the
  verification); one not started or stopped by then is left out (`Upper_bound_2::skipped`). If
  the deadline passes before a plan is made and verified, `upper_bound_2()` throws
  `Time_limit_reached`. Default: none.
  */
  std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)();
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
A grid cell: the square `[o.x + i w, o.x + (i + 1) w] x [o.y + j w, o.y + (j + 1) w]` of a
grid of width w and origin o (each convex polygon of the plan has its own).
*/
struct Grid_cell_2
{
  long i = 0; ///< column
  long j = 0; ///< row
  bool operator==(const Grid_cell_2& o) const { return i == o.i && j == o.j; } ///< same cell
  bool operator!=(const Grid_cell_2& o) const { return !(*this == o); }        ///< another cell
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
The upper bound of `upper_bound_2()`, with everything that led to it: the peels (if any), the
decomposition, the transit squares, the grids and the components of the grid plan, the plan
(the peels' entries first, then one entry per component), and the verifier's verdict.
*/
template <class K>
struct Upper_bound_2
{
  Plan_2<K> plan;                              ///< the certificate: pieces and moves ("divsep-plan-1")
  Convex_decomposition_2<K> decomposition;     ///< box - A in convex polygons, full or empty
  std::vector<Transit_square_2<K>> transit_squares; ///< of every adjacent pair, both ways, and to the exit
  Grid_2<K> grid;                              ///< spanning tree and width
  std::vector<std::size_t> parent_square;      ///< per polygon: its transit square towards the exit (tree edge)
  std::vector<typename K::FT> polygon_width;   ///< per polygon: the width of its grid (at least 2 `grid.width`)
  std::vector<typename K::Point_2> polygon_origin; ///< per polygon: the origin of its grid (cell (0, 0) lies in its transit square)
  std::vector<std::size_t> polygon_order;      ///< the polygons, breadth first from the exit (the order they are emptied)
  std::vector<std::size_t> component_polygon;  ///< per component (plan piece `first_component` + k): the convex polygon it was cut from
  std::vector<Grid_cell_2> component_cell;     ///< per component: its grid cell
  std::size_t components_in_squares = 0;       ///< components inside their polygon's transit square (moved first; 0 with grouped cells)
  Grouping grouping = Grouping::none;          ///< how the plan was made (`none`, `paper`, `peel` or `paths`)
  std::vector<typename K::Vector_2> peels;     ///< the directions of the peels, in order
  std::vector<std::size_t> peel_region_counts; ///< per peel: its connected regions (pieces)
  std::size_t peel_regions = 0;                ///< pieces made by peeling (connected regions)
  std::size_t path_regions = 0;                ///< pieces made by path peeling (`Grouping::paths`), each one connected region
  /// the path pieces made before the last four became smaller than the cells (see \ref secDPPathPeeling;
  /// the later ones undone in the other plan tried; 0: not noted)
  std::size_t path_small_from = 0;
  std::size_t cell_regions = 0;                ///< pieces made by cell escapes (`Grouping::paths`), each of one or more convex cells
  typename K::FT cell_width = 0;               ///< the width of the grouped grid cells (0: no grid grouping)
  std::vector<Grid_round_2> grid_rounds;       ///< the rounds of `grid_grouping_2()` kept
  std::size_t grid_groups = 0;                 ///< pieces made of grouped grid cells
  std::size_t grid_cells = 0;                  ///< grid cells they consist of
  std::size_t first_component = 0;             ///< the plan's pieces from here on are the grid components
  std::size_t pieces_without_grouping = 0;     ///< with grouping: the pieces of the plan without grouping (0: its grid too fine)
  std::vector<std::pair<Grouping, std::size_t>> tried; ///< with grouping: the pieces of each plan made (`none` first, unless its grid was too fine), after merging
  std::vector<Grouping> skipped; ///< groupings of `best` not tried, or not finished, within `Upper_bound_options::deadline`
  /// The deadline ended rounds of grouped cells or the merging early in the plan kept (still a
  /// valid plan; without the deadline it might have had fewer pieces).
  bool truncated = false;
  /// Path peeling ended at `Upper_bound_options::path_seconds` in the `paths` plan made (kept
  /// or not); without that end it might have made more pieces.
  bool path_stopped = false;
  /// Cell escapes ended at `Upper_bound_options::path_seconds` in the `paths` plan made (kept or
  /// not), the cells not tried left to the grid plan.
  bool cells_stopped = false;
  std::size_t simplified_vertices = 0;         ///< the vertices of the simplified A the plan was made among (0: A itself, \ref secDPSimplified)
  std::size_t sliver_triangles = 0;            ///< the triangles of the slivers of B between A and its simplification
  std::size_t slivers_carried = 0;             ///< of them, those carried along by the pieces next to them
  std::size_t sliver_regions = 0;              ///< pieces of slivers sent after the pieces next to them
  std::size_t merges = 0;                      ///< pieces merged into an adjacent one (`merge_pieces_2()`)
  std::size_t merged_regions = 0;              ///< connected regions fewer by merging than the stages' counts say (beyond the merged grid components)
  bool merged = false;                         ///< the merging has run on the plan (`upper_bound_2()` merges each plan once)
  Plan_verdict verification;                   ///< of `plan` (not run when the options say so)
  /// Wall-clock seconds of the stages.
  struct Timings
  {
    double peeling = 0;         ///< directional peeling
    double path_peeling = 0;    ///< path peeling (`Grouping::paths`)
    double cell_escapes = 0;    ///< cell escapes (`Grouping::paths`)
    double grouping = 0;        ///< grouped grid cells
    double merging = 0;         ///< `merge_pieces_2()`
    double simplification = 0;  ///< the simplification of A and its slivers (beyond the plan made among the simplified A)
    double decomposition = 0;   ///< `convex_decomposition_2()`
    double transit_squares = 0; ///< `transit_squares_2()`
    double grid = 0;            ///< the grid, its tree and the polygons' grids
    double components = 0;      ///< the components of the grid plan
    double plan = 0;            ///< the moves of the grid plan
    double verification = 0;    ///< `verify_plan_2()`
    double total = 0;           ///< all of it, with every grouping tried
  };
  Timings timings; ///< see `Timings`

  /// the smallest and the largest of the polygons' grid widths (0, 0 without polygons)
  std::pair<typename K::FT, typename K::FT> width_range() const
  {
    if(polygon_width.empty()) return {0, 0};
    const auto mm = std::minmax_element(polygon_width.begin(), polygon_width.end());
    return {*mm.first, *mm.second};
  }
  /// the grid components (pieces of the plan from `first_component` on)
  std::size_t components() const { return component_cell.size(); }
  /// the pieces B is cut into: every connected region a piece (a plan entry of a peel may move several at once)
  std::size_t pieces() const { return peel_regions + path_regions + cell_regions + sliver_regions + grid_groups + components() - merged_regions; }
  std::size_t moves() const { return plan.moves.size(); } ///< the moves of the plan
};

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_RESULT_2_H
