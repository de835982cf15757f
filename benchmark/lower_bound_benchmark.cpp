// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the exact lower bound (package 1), graphical and linear-algebraic methods.
//
//   lower_bound_benchmark table DATA_DIR     the bundled shapes (both vertex models, K = 3 and 5)
//                                            next to the paper's Table I, then the real outlines;
//                                            each row by both methods, their maximal sets compared
//   lower_bound_benchmark methods N [SEED]   one random star with N edges: seconds of the four
//                                            candidate engines to the maximal sets (pairs only up
//                                            to 128 edges), then the cover
//   lower_bound_benchmark scaling N [SEED]   one random star-shaped polygon with N edges frozen in
//                                            ice: seconds per stage and the peak memory of the process
//   lower_bound_benchmark star N [SEED]      the WKT of that polygon (to run divsep on it)
//   lower_bound_benchmark cover-compare F... the minimum cover by our branch and bound and by
//                                            GLPK's MIP solver (CGAL::GLPK_mixed_integer_program_traits)
//
// Every result's certificate is re-checked (verify_lower_bound_2) before it is printed.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#ifdef CGAL_USE_GLPK
#include <CGAL/GLPK_mixed_integer_program_traits.h>
#endif

#include <chrono>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
namespace SLB = CGAL::Separation_lower_bound_2;

namespace {

double peak_mib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

SLB::Lower_bound_2<K> run(const SLB::Interlocked_pair_2<K>& pair, SLB::Vertex_model model, std::size_t k, double limit,
                          SLB::Candidate_engine engine = SLB::Candidate_engine::line_walk, bool local_dominance = true)
{
  SLB::Lower_bound_options o;
  o.engine = engine;
  o.local_dominance = local_dominance;
  o.vertex_model = model;
  o.points_per_edge = k;
  o.cover.time_limit_seconds = limit;
  SLB::Lower_bound_2<K> r = SLB::compute_lower_bound_2(pair, o);
  const std::string problem = SLB::verify_lower_bound_2(r).problem;
  if(!problem.empty()) {
    std::cerr << "certificate check failed: " << problem << "\n";
    std::exit(3);
  }
  return r;
}

std::vector<SLB::Bitset> sorted_sets(std::vector<SLB::Bitset> v)
{
  std::sort(v.begin(), v.end());
  return v;
}

// One instance by both methods (graphical: line walk; algebraic: cone arrangement).
std::string row(const std::string& name, const SLB::Interlocked_pair_2<K>& pair, SLB::Vertex_model model, std::size_t k)
{
  const auto r = run(pair, model, k, 600);
  const auto a = run(pair, model, k, 600, SLB::Candidate_engine::cone_arrangement);
  // the distinct sets of all candidates (the default run drops most non-maximal ones before counting)
  const auto all = run(pair, model, k, 600, SLB::Candidate_engine::line_walk, false);
  const bool same = a.lower_bound == r.lower_bound && sorted_sets(a.maximal_sets) == sorted_sets(r.maximal_sets);
  char buf[640];
  std::snprintf(buf, sizeof buf, "| %s | %zu | %s | %zu | %zu | %zu | %zu | %zu | %zu | %zu | %s | %.3f | %zu | %zu | %.3f | %s |",
                name.c_str(), pair.atomic().size(), SLB::to_string(r.vertex_model), r.points_per_edge, r.contacts.size(),
                r.lines, r.arrangement_vertices, all.distinct_sets, r.maximal_sets.size(), r.lower_bound,
                r.cover.optimal ? "yes" : "no", r.timings.total, a.arrangement_vertices, a.maximal_sets.size(),
                a.timings.total, same && all.maximal_sets.size() == r.maximal_sets.size() ? "yes" : "NO");
  return buf;
}

const char* header =
  "| shape | edges of A | vertex model | K | contacts | normal lines | arrangement vertices | distinct sets | maximal sets | lower bound | exact | seconds "
  "| algebraic: sphere vertices | algebraic: maximal sets | algebraic: seconds | same sets and bound |\n"
  "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|";

int table(const std::string& dir)
{
  const std::map<std::string, std::pair<int, double>> paper = {
    {"cavity", {2, 0.2018}}, {"spiral", {3, 1.8764}}, {"dumbbell", {4, 7.2543}}, {"mammoth", {3, 540.327}}};
  std::cout << "## Bundled shapes (our reconstructions) next to the paper's Table I\n\n"
            << "Paper, Table I (2016 MacBook Pro, set cover size and time): cavity 2 (0.20 s), spiral 3 (1.88 s), "
               "dumbbell 4 (7.25 s), mammoth 3 (540 s).\n\n"
            << header << "\n";
  for(const std::string name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(dir + "/" + name + ".wkt");
    for(auto model : {SLB::Vertex_model::strong, SLB::Vertex_model::paper})
      for(std::size_t k : {3, 5}) std::cout << row(name, pair, model, k) << std::endl;
  }
  std::cout << "\n## Real outlines (examples/data/real), strong model, K = 3\n\n" << header << "\n";
  std::vector<std::string> files;
  for(const auto& e : std::filesystem::directory_iterator(dir + "/real"))
    if(e.path().extension() == ".wkt") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for(const std::string& f : files) {
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(f);
    std::cout << row(std::filesystem::path(f).stem().string(), pair, SLB::Vertex_model::strong, 3) << std::endl;
  }
  return 0;
}

// A random star-shaped polygon with n vertices: sorted random angles, radii in [50, 100],
// coordinates with 4 decimals (exact decimals).
CGAL::Polygon_2<K> random_star(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * 3.14159265358979323846), radius(50, 100);
  std::vector<double> a(static_cast<std::size_t>(n));
  for(double& t : a) t = angle(rng);
  std::sort(a.begin(), a.end());
  CGAL::Polygon_2<K> p;
  for(double t : a) {
    const double r = radius(rng);
    char x[32], y[32];
    std::snprintf(x, sizeof x, "%.4f", r * std::cos(t));
    std::snprintf(y, sizeof y, "%.4f", r * std::sin(t));
    p.push_back(K::Point_2(SLB::parse_exact_number<K::FT>(x), SLB::parse_exact_number<K::FT>(y)));
  }
  return p;
}

int scaling(int n, unsigned seed, double limit)
{
  const SLB::Interlocked_pair_2<K> pair(random_star(n, seed));
  const auto r = run(pair, SLB::Vertex_model::strong, 3, limit);
  const char* kind = r.cover.optimal ? "exact"
                     : (r.cover.search_bound > 0 && r.lower_bound == r.cover.search_bound) ? "search levels"
                     : (r.cover.has_lp && r.lower_bound == r.cover.lp_bound) ? (r.cover.lp_converged ? "LP dual" : "LP dual (rounds stopped)")
                     : (r.lower_bound == r.cover.independent.size()) ? "independent contacts" : "greedy/H(d)";
  // the bound was proven once the cover engine had it: everything before the cover, plus its time to the bound
  const double proven_at = r.timings.total - r.timings.cover + r.cover.timings.to_bound;
  std::printf("| %d | %zu | %zu | %zu | %zu | %zu | %zu | %zu | %s | %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f |\n", n,
              r.contacts.size(), r.lines, r.arrangement_vertices, r.candidate_motions, r.maximal_sets.size(), r.lower_bound,
              r.cover.cover.size(), kind, r.cover.timed_out ? "yes" : "no", r.timings.arrangement + r.timings.candidates,
              r.cover.timings.lp, proven_at, r.timings.cover, r.timings.total, peak_mib());
  return 0;
}

// One random star by the four candidate engines: seconds to enumerate the candidates and reduce
// them to the maximal sets (arrangement construction included), whether all engines found the
// same maximal sets, then the set cover (solved once: it does not depend on the engine) and the
// total of the default engine.
int methods(int n, unsigned seed)
{
  const SLB::Interlocked_pair_2<K> pair(random_star(n, seed));
  const auto r = run(pair, SLB::Vertex_model::strong, 3, 60);
  const auto& contacts = r.contacts;
  std::vector<double> secs;
  std::vector<std::size_t> vertices;
  bool same = true;
  auto time_family = [&](auto enumerate, std::size_t vertex_count_hint) {
    const auto t = std::chrono::steady_clock::now();
    const auto family = enumerate();
    secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
    same = same && sorted_sets(family.first.sets) == sorted_sets(r.maximal_sets);
    vertices.push_back(family.second ? family.second : vertex_count_hint);
  };
  typedef SLB::Normal_line_walk_2<K>::Candidate Candidate;
  time_family([&] {
    SLB::Normal_line_walk_2<K> w(contacts); // as compute_lower_bound_2 runs it: keys, local dominance test
    auto f = SLB::maximal_family_of<K, Candidate>(
      contacts.size(), [&](auto g) { w.for_each_keyed_candidate(g, true); }, [&](const Candidate& c) { return w.motion(c); },
      w.local_test_is_complete());
    return std::make_pair(std::move(f), w.number_of_vertices());
  }, 0);
  time_family([&] {
    SLB::Normal_line_walk_2<K> w(contacts); // every candidate through the global dominance filter
    auto f = SLB::maximal_family_of<K, Candidate>(
      contacts.size(), [&](auto g) { w.for_each_keyed_candidate(g); }, [&](const Candidate& c) { return w.motion(c); });
    return std::make_pair(std::move(f), w.number_of_vertices());
  }, 0);
  time_family([&] {
    SLB::Normal_line_arrangement_2<K> a(contacts);
    auto f = SLB::maximal_family<K>(contacts.size(), [&](auto g) { a.for_each_candidate(g); });
    return std::make_pair(std::move(f), a.number_of_vertices());
  }, 0);
  time_family([&] {
    SLB::Twist_cone_arrangement_2<K> c(contacts);
    auto f = SLB::maximal_family<K>(contacts.size(), [&](auto g) { c.for_each_candidate(g); });
    return std::make_pair(std::move(f), c.number_of_vertices());
  }, 0);
  if(n <= 128)
    time_family([&] {
      auto f = SLB::maximal_family<K>(contacts.size(), [&](auto g) { SLB::for_each_null_space_candidate(contacts, g); });
      return std::make_pair(std::move(f), std::size_t(0));
    }, 0);
  std::printf("| %d | %zu | %zu | %zu |", n, contacts.size(), r.maximal_sets.size(), r.lower_bound);
  for(std::size_t i = 0; i < 5; ++i) {
    if(i < secs.size()) std::printf(" %.3f |", secs[i]);
    else std::printf(" - |");
  }
  std::printf(" %zu | %zu | %s | %.3f | %.3f |\n", vertices[0], vertices[3], same ? "yes" : "NO", r.timings.cover, r.timings.total);
  return same ? 0 : 3;
}

// The same minimum set cover solved by our branch and bound and by GLPK's MIP solver through
// CGAL::GLPK_mixed_integer_program_traits (binary variables, no time limit).
int cover_compare(const std::vector<std::string>& files)
{
  std::cout << "| instance | contacts | maximal sets | minimum (ours) | ours s | minimum (GLPK MIP) | GLPK MIP s |\n"
            << "|---|---|---|---|---|---|---|\n";
  for(const std::string& f : files) {
    const auto pair = SLB::read_interlocked_pair_wkt_file<K>(f);
    const auto r = run(pair, SLB::Vertex_model::strong, 3, 600);
    std::string mip = "-", mip_s = "-";
#ifdef CGAL_USE_GLPK
    typedef CGAL::GLPK_mixed_integer_program_traits<double> MIP;
    MIP solver;
    std::vector<MIP::Variable*> x;
    for(std::size_t s = 0; s < r.maximal_sets.size(); ++s) x.push_back(solver.create_variable(MIP::Variable::BINARY, 0, 1));
    for(std::size_t c = 0; c < r.contacts.size(); ++c) {
      MIP::Linear_constraint* row = solver.create_constraint(1, MIP::Variable::infinity());
      for(std::size_t s = 0; s < r.maximal_sets.size(); ++s)
        if(r.maximal_sets[s][c]) row->add_coefficient(x[s], 1.0);
    }
    MIP::Linear_objective* obj = solver.create_objective(MIP::Linear_objective::MINIMIZE);
    for(auto* v : x) obj->add_coefficient(v, 1.0);
    const auto t = std::chrono::steady_clock::now();
    const bool ok = solver.solve();
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    if(ok) {
      double total = 0;
      for(auto* v : x) total += v->solution_value(true);
      mip = std::to_string(static_cast<long>(std::lround(total)));
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", secs);
    mip_s = buf;
#endif
    std::printf("| %s | %zu | %zu | %zu%s | %.3f | %s | %s |\n", std::filesystem::path(f).stem().string().c_str(),
                r.contacts.size(), r.maximal_sets.size(), r.lower_bound, r.cover.optimal ? "" : " (bound)", r.timings.cover,
                mip.c_str(), mip_s.c_str());
    std::fflush(stdout);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if(mode == "table" && argc > 2) return table(argv[2]);
    if(mode == "star" && argc > 2) { // the WKT of the scaling instance, for divsep
      SLB::write_polygon_wkt(std::cout, random_star(std::stoi(argv[2]), argc > 3 ? static_cast<unsigned>(std::stoul(argv[3])) : 1u));
      std::cout << "\n";
      return 0;
    }
    if(mode == "methods" && argc > 2)
      return methods(std::stoi(argv[2]), argc > 3 ? static_cast<unsigned>(std::stoul(argv[3])) : 1u);
    if(mode == "cover-compare" && argc > 2) return cover_compare(std::vector<std::string>(argv + 2, argv + argc));
    if(mode == "scaling" && argc > 2)
      return scaling(std::stoi(argv[2]), argc > 3 ? static_cast<unsigned>(std::stoul(argv[3])) : 1u,
                     argc > 4 ? std::stod(argv[4]) : 60.0);
  } catch(const SLB::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: lower_bound_benchmark table DATA_DIR | scaling N [SEED] [COVER_SECONDS] | methods N [SEED] | star N [SEED] | cover-compare FILE...\n";
  return 2;
}
