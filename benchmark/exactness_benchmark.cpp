// SPDX-License-Identifier: GPL-3.0-or-later
// The exactness benchmark: where do the paper's floating-point computations give wrong or
// invalid lower bounds, and what does exactness cost?
//
//   exactness_benchmark DATA_DIR [--figure F.svg]
//
// For every input (bundled shapes, leaves, rectilinear combs and crenellated squares, nearly
// parallel edges; each also translated by 1e6 and 1e9 and scaled by 1e-6, exactly) it computes
// the exact bound (graphical method, line walk, strong model, K = 3) and runs every baseline of
// float_baselines.h in a child process of its own (so that a crash, an assertion or a hang is
// recorded as a result), then judges each baseline exactly: its bound against the exact one,
// its sets against the exact predicates, the exact maximal sets it missed.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/IO/SVG.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <float_baselines.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_2 Point;
namespace SLB = CGAL::Separation_lower_bound_2;
namespace B = divsep_baseline;
typedef SLB::Interlocked_pair_2<K> Pair;

namespace {

const unsigned child_seconds = 60;

SLB::Set_cover::Options cover_options()
{
  SLB::Set_cover::Options o;
  o.time_limit_seconds = 20;
  return o;
}

double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// ---- inputs ----------------------------------------------------------------------------------

CGAL::Polygon_2<K> polygon(const std::vector<std::pair<FT, FT>>& pts)
{
  CGAL::Polygon_2<K> p;
  for(const auto& q : pts) p.push_back(Point(q.first, q.second));
  return p;
}

// a comb: `teeth` teeth of width 1 and height 3 on a base of height 1
CGAL::Polygon_2<K> comb(int teeth)
{
  std::vector<std::pair<FT, FT>> pts{{0, 0}, {2 * teeth - 1, 0}};
  for(int i = teeth - 1; i >= 0; --i) {
    pts.push_back({2 * i + 1, 4});
    pts.push_back({2 * i, 4});
    if(i > 0) {
      pts.push_back({2 * i, 1});
      pts.push_back({2 * i - 1, 1});
    }
  }
  return polygon(pts); // closes along x = 0
}

// a crenellated square: `t` notches of width 1 and depth 1 on each side of a square of side 2t + 3
CGAL::Polygon_2<K> crenellated(int t)
{
  const int s = 2 * t + 3;
  std::vector<std::pair<FT, FT>> pts;
  auto side = [&](auto at) { // at(u, depth) along one side, u from 0 to s
    for(int i = 0; i < t; ++i) {
      const int u = 2 * i + 2;
      pts.push_back(at(u, 0));
      pts.push_back(at(u, 1));
      pts.push_back(at(u + 1, 1));
      pts.push_back(at(u + 1, 0));
    }
  };
  pts.push_back({0, 0});
  side([&](int u, int d) { return std::make_pair(FT(u), FT(d)); });
  pts.push_back({s, 0});
  side([&](int u, int d) { return std::make_pair(FT(s - d), FT(u)); });
  pts.push_back({s, s});
  side([&](int u, int d) { return std::make_pair(FT(s - u), FT(s - d)); });
  pts.push_back({0, s});
  side([&](int u, int d) { return std::make_pair(FT(d), FT(s - u)); });
  return polygon(pts);
}

// nearly parallel edges: a notch 2e-9 wide whose walls differ in direction by about 2e-10, and a
// top side bent by 1e-9 (two edges at an angle of about 2e-10)
CGAL::Polygon_2<K> slivers()
{
  const FT e = SLB::parse_exact_number<FT>("1e-9");
  return polygon({{0, 0}, {10, 0}, {10, 10}, {FT(7) + 2 * e, 10}, {FT(7) + e, 1}, {7, 10}, {5, FT(10) + e}, {0, 10}});
}

struct Input
{
  std::string name;
  Pair pair;
};

Pair transformed(const Pair& p, const FT& scale, const FT& shift)
{
  auto map = [&](const CGAL::Polygon_2<K>& q) {
    CGAL::Polygon_2<K> r;
    for(const Point& v : q.vertices()) r.push_back(Point(v.x() * scale + shift, v.y() * scale + shift));
    return r;
  };
  if(p.has_default_divisible()) return Pair(map(p.atomic()));
  CGAL::Polygon_with_holes_2<K> b(map(p.divisible().outer_boundary()));
  for(auto h = p.divisible().holes_begin(); h != p.divisible().holes_end(); ++h) b.add_hole(map(*h));
  return Pair(map(p.atomic()), b);
}

std::vector<Input> inputs(const std::string& dir)
{
  std::vector<Input> base;
  for(const std::string name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"})
    base.push_back({name, SLB::read_interlocked_pair_wkt_file<K>(dir + "/" + name + ".wkt")});
  base.push_back({"leaves 5", Pair(SLB::generate_leaves_2<K>(5))});
  base.push_back({"leaves 12", Pair(SLB::generate_leaves_2<K>(12))});
  base.push_back({"comb 6", Pair(comb(6))});
  base.push_back({"crenellated 3", Pair(crenellated(3))});
  base.push_back({"slivers", Pair(slivers())});
  std::vector<Input> out;
  const FT one(1), zero(0);
  for(const Input& in : base) {
    out.push_back(in);
    out.push_back({in.name + " +1e6", transformed(in.pair, one, SLB::parse_exact_number<FT>("1e6"))});
    out.push_back({in.name + " +1e9", transformed(in.pair, one, SLB::parse_exact_number<FT>("1e9"))});
    out.push_back({in.name + " x1e-6", transformed(in.pair, SLB::parse_exact_number<FT>("1e-6"), zero)});
  }
  return out;
}

// ---- isolation -------------------------------------------------------------------------------

// Runs `f` in a child process; its judgement comes back through a pipe. A signal, a CGAL
// assertion (an exception) or a hang (killed after child_seconds) is reported as the status.
B::Judgement isolated(const std::function<B::Judgement()>& f)
{
  int fd[2];
  if(pipe(fd) != 0) { B::Judgement j; j.status = "pipe failed"; return j; }
  std::cout.flush();
  const pid_t pid = fork();
  if(pid == 0) {
    close(fd[0]);
    alarm(child_seconds);
    B::Judgement j;
    try {
      j = f();
    } catch(const std::exception& e) {
      std::string w = e.what();
      const auto nl = w.find('\n');
      j.status = "exception: " + w.substr(0, (std::min)(nl, std::size_t(70)));
    }
    for(char& c : j.status) if(c == '\t' || c == '\n' || c == '|') c = ' ';
    std::ostringstream os;
    os << j.status << '\t' << j.sets << '\t' << j.lower_bound << '\t' << j.optimal << '\t' << j.invalid_cover << '\t'
       << j.invalid_sets << '\t' << j.unsound_sets << '\t' << j.missed << '\t' << j.seconds << '\n';
    const std::string s = os.str();
    if(write(fd[1], s.data(), s.size()) < 0) _exit(2);
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buf[512];
  ssize_t got;
  while((got = read(fd[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(got));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  B::Judgement j;
  if(WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    j.status = sig == SIGALRM ? "hang (killed after " + std::to_string(child_seconds) + " s)"
             : sig == SIGSEGV ? "crash (SIGSEGV)"
             : sig == SIGABRT ? "abort (SIGABRT)"
                              : "killed by signal " + std::to_string(sig);
    return j;
  }
  std::istringstream is(text);
  std::getline(is, j.status, '\t');
  is >> j.sets >> j.lower_bound >> j.optimal >> j.invalid_cover >> j.invalid_sets >> j.unsound_sets >> j.missed >> j.seconds;
  if(!is) j.status = "no result (exit " + std::to_string(WEXITSTATUS(status)) + ")";
  return j;
}

template <class KF, class Family>
B::Judgement judged(const SLB::Lower_bound_2<K>& exact, const std::vector<SLB::Contact_point_2<KF>>& contacts, Family family)
{
  const auto t = std::chrono::steady_clock::now();
  const SLB::Maximal_family_2<KF> f = family(contacts);
  return B::judge<K>(exact.contacts, exact.maximal_sets, f, cover_options(), since(t));
}

template <class Engine, class KF>
SLB::Maximal_family_2<KF> by_engine(const std::vector<SLB::Contact_point_2<KF>>& contacts)
{
  Engine e(contacts);
  return SLB::maximal_family<KF>(contacts.size(), [&](auto g) { e.for_each_candidate(g); });
}

// ---- the tables --------------------------------------------------------------------------------

const char* baseline_names[] = {"float_pairwise", "float_triangulated", "Normal_line_walk_2<double>",
                                "Normal_line_walk_2<Epick>", "Normal_line_arrangement_2<double>",
                                "Normal_line_arrangement_2<Epick>", "Twist_cone_arrangement_2<double>",
                                "Twist_cone_arrangement_2<Epick>"};
const std::size_t number_of_baselines = 8;

std::vector<B::Judgement> run_baselines(const SLB::Lower_bound_2<K>& exact)
{
  typedef B::Double_kernel KD;
  typedef B::Epick KI;
  const auto cd = B::rounded_contacts<KD>(exact.contacts);
  const auto ci = B::rounded_contacts<KI>(exact.contacts);
  std::vector<B::Judgement> out;
  out.push_back(isolated([&] { return judged(exact, cd, [](const auto& c) { return B::float_pairwise<KD>(c); }); }));
  out.push_back(isolated([&] { return judged(exact, cd, [](const auto& c) { return B::float_triangulated<KD>(c); }); }));
  out.push_back(isolated([&] { return judged(exact, cd, [](const auto& c) { return by_engine<SLB::Normal_line_walk_2<KD>>(c); }); }));
  out.push_back(isolated([&] { return judged(exact, ci, [](const auto& c) { return by_engine<SLB::Normal_line_walk_2<KI>>(c); }); }));
  out.push_back(isolated([&] { return judged(exact, cd, [](const auto& c) { return by_engine<SLB::Normal_line_arrangement_2<KD>>(c); }); }));
  out.push_back(isolated([&] { return judged(exact, ci, [](const auto& c) { return by_engine<SLB::Normal_line_arrangement_2<KI>>(c); }); }));
  out.push_back(isolated([&] { return judged(exact, cd, [](const auto& c) { return by_engine<SLB::Twist_cone_arrangement_2<KD>>(c); }); }));
  out.push_back(isolated([&] { return judged(exact, ci, [](const auto& c) { return by_engine<SLB::Twist_cone_arrangement_2<KI>>(c); }); }));
  return out;
}

std::string verdict(const B::Judgement& j, std::size_t exact_lb)
{
  if(j.status != "ok") return j.status;
  std::string v = std::to_string(j.lower_bound);
  if(!j.optimal) v += " (bound)";
  if(j.lower_bound > exact_lb) v += " **too high**";
  if(j.lower_bound < exact_lb) v += " (too low)";
  return v;
}

// The figure: a float cover set that claims a contact its motion cannot free, zoomed to the
// scale of the error (display only; the distances are computed exactly).
bool write_figure(const std::string& file, const Input& in, const SLB::Lower_bound_2<K>& exact)
{
  typedef B::Double_kernel KD;
  const auto cd = B::rounded_contacts<KD>(exact.contacts);
  const auto f = B::float_pairwise<KD>(cd);
  for(std::size_t s = 0; s < f.sets.size(); ++s) {
    const SLB::Motion_2<K> m = B::exact_motion<K>(f.motions[s]);
    if(!m.is_rotation()) continue;
    for(std::size_t c = f.sets[s].find_first(); c != SLB::Bitset::npos; c = f.sets[s].find_next(c)) {
      const auto& ct = exact.contacts[c];
      if(SLB::is_feasible(ct, m)) continue;
      // the violated constraint and the signed distance of the centre from its exact normal line
      std::size_t k = 0;
      while(k + 1 < ct.normals.size() && SLB::constraint_sign<K>(ct.point, ct.normals[k], m) >= 0) ++k;
      const K::Vector_2& n = ct.normals[k];
      const FT cross = (m.center.x() - ct.point.x()) * n.y() - (m.center.y() - ct.point.y()) * n.x();
      const double dist = CGAL::to_double(cross) / std::sqrt(CGAL::to_double(n.squared_length()));
      const double w = 8 * std::abs(dist);
      SLB::Svg_canvas svg(-w, -w, w, w, 640, 86);
      // the line p + t n drawn through its foot from the centre, computed exactly relative to the centre
      auto draw_line = [&](const Point& p, const K::Vector_2& d, const std::string& color, double width, const std::string& extra) {
        const FT t = -((p - m.center) * d) / d.squared_length();
        const K::Vector_2 foot = (p - m.center) + d * t;
        const double fx = CGAL::to_double(foot.x()), fy = CGAL::to_double(foot.y());
        const double dx = CGAL::to_double(d.x()), dy = CGAL::to_double(d.y()), L = 0.98 * w / std::hypot(dx, dy);
        svg.line(fx - L * dx, fy - L * dy, fx + L * dx, fy + L * dy, color, width, extra);
      };
      draw_line(ct.point, n, "#2e7d32", 2, "");
      const auto& cf = cd[c];
      draw_line(Point(FT(cf.point.x()), FT(cf.point.y())), K::Vector_2(FT(cf.normals[k].x()), FT(cf.normals[k].y())), "#ef6c00", 1.5,
                "stroke-dasharray=\"6 4\"");
      svg.circle(0, 0, 5, "#c62828", "#111", "the float centre, read exactly");
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s: float_pairwise set %zu claims contact %zu (%s rotation)", in.name.c_str(), s, c,
                    m.sign > 0 ? "ccw" : "cw");
      svg.label(12, 20, buf, 13, "#111", "bold");
      std::snprintf(buf, sizeof buf, "centre (%.17g, %.17g): %.3g on the wrong side of the exact normal line", CGAL::to_double(m.center.x()),
                    CGAL::to_double(m.center.y()), std::abs(dist));
      svg.label(12, 38, buf, 12);
      std::snprintf(buf, sizeof buf, "exactly, this motion pushes the contact into A; the window is %.3g wide", 2 * w);
      svg.label(12, 54, buf, 12);
      double x = svg.legend_entry(12, 76, "#2e7d32", "exact normal line");
      x = svg.legend_entry(x, 76, "#ef6c00", "normal line of the rounded contact");
      svg.legend_entry(x, 76, "#c62828", "float rotation centre", true);
      std::ofstream out(file);
      svg.write(out);
      return true;
    }
  }
  return false;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: exactness_benchmark DATA_DIR [--figure F.svg]\n";
    return 2;
  }
  const std::string figure = argc > 3 && std::string(argv[2]) == "--figure" ? argv[3] : "";
  bool figure_written = figure.empty();
  std::vector<std::vector<std::string>> kernel_rows;
  std::cout << "## The paper's floating-point baselines against the exact bound\n\n"
            << "Exact: graphical method (line walk), strong model, K = 3; seconds from the contact points to the certified "
               "bound. Per baseline: its bound (same set-cover engine; **too high** = not a lower bound at all), its cover "
               "sets that claim a contact their reported motion cannot free (judged exactly), its unsound sets (in no exact "
               "maximal set: no rigid motion frees them), the exact maximal sets it missed, its seconds (candidates, "
               "maximal sets and cover). Invalid maximal sets in all: second table.\n\n"
            << "| input | contacts | exact LB | exact maximal sets | exact s | float_pairwise LB | invalid cover sets | unsound | missed | s "
               "| float_triangulated LB | invalid cover sets | unsound | missed | s | exact / float_pairwise time |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::size_t wrong_pairwise = 0, wrong_triangulated = 0, total = 0;
  std::size_t too_high[2] = {0, 0}, too_low[2] = {0, 0}, bad_cover[2] = {0, 0};
  std::vector<std::size_t> kernel_failed(number_of_baselines, 0), kernel_wrong_bound(number_of_baselines, 0),
                           kernel_unsound(number_of_baselines, 0);
  double exact_sum = 0, float_sum = 0;
  for(const Input& in : inputs(argv[1])) {
    SLB::Lower_bound_options o;
    o.cover = cover_options();
    const SLB::Lower_bound_2<K> exact = SLB::compute_lower_bound_2(in.pair, o);
    const std::string problem = SLB::verify_lower_bound_2(exact).problem;
    if(!problem.empty()) {
      std::cerr << in.name << ": exact certificate does not check: " << problem << "\n";
      return 3;
    }
    const double exact_s = exact.timings.total - exact.timings.contacts;
    const auto js = run_baselines(exact);
    ++total;
    auto wrong = [&](const B::Judgement& j) {
      return j.status != "ok" || j.lower_bound != exact.lower_bound || j.invalid_cover > 0 || j.unsound_sets > 0 || j.missed > 0;
    };
    wrong_pairwise += wrong(js[0]);
    wrong_triangulated += wrong(js[1]);
    for(std::size_t b = 0; b < 2; ++b) {
      too_high[b] += js[b].status == "ok" && js[b].lower_bound > exact.lower_bound;
      too_low[b] += js[b].status == "ok" && js[b].lower_bound < exact.lower_bound;
      bad_cover[b] += js[b].status == "ok" && js[b].invalid_cover > 0;
    }
    char buf[1024];
    std::snprintf(buf, sizeof buf, "| %s | %zu | %zu | %zu | %.3f | %s | %zu | %zu | %zu | %.3f | %s | %zu | %zu | %zu | %.3f | %s |",
                  in.name.c_str(), exact.contacts.size(), exact.lower_bound, exact.maximal_sets.size(), exact_s,
                  verdict(js[0], exact.lower_bound).c_str(), js[0].invalid_cover, js[0].unsound_sets, js[0].missed,
                  js[0].seconds, verdict(js[1], exact.lower_bound).c_str(), js[1].invalid_cover, js[1].unsound_sets,
                  js[1].missed, js[1].seconds,
                  js[0].status == "ok" && js[0].seconds > 0 ? (std::to_string(exact_s / js[0].seconds).substr(0, 5)).c_str() : "-");
    std::cout << buf << std::endl;
    if(js[0].status == "ok") { exact_sum += exact_s; float_sum += js[0].seconds; }
    std::vector<std::string> row{in.name};
    for(std::size_t b = 2; b < number_of_baselines; ++b) {
      const auto& j = js[b];
      row.push_back(verdict(j, exact.lower_bound) +
                    (j.status == "ok" ? " / " + std::to_string(j.invalid_sets) + " / " + std::to_string(j.unsound_sets) + " / " +
                                            std::to_string(j.missed)
                                      : ""));
    }
    kernel_rows.push_back(row);
    for(std::size_t b = 2; b < number_of_baselines; ++b) {
      kernel_failed[b] += js[b].status != "ok";
      kernel_wrong_bound[b] += js[b].status == "ok" && js[b].lower_bound != exact.lower_bound;
      kernel_unsound[b] += js[b].status == "ok" && js[b].unsound_sets > 0;
    }
    if(!figure_written && js[0].status == "ok" && js[0].invalid_sets > 0) figure_written = write_figure(figure, in, exact);
  }
  std::printf("\nInputs: %zu. Wrong somewhere (bound, invalid cover set, unsound or missed sets, or a failure): float_pairwise on "
              "%zu, float_triangulated on %zu. Bound too high (not a lower bound): float_pairwise on %zu, float_triangulated on %zu; "
              "too low: %zu and %zu. A cover set its motion does not free: %zu and %zu inputs. Sum of seconds where "
              "float_pairwise ran: exact %.3f, float_pairwise %.3f (ratio %.2f).\n",
              total, wrong_pairwise, wrong_triangulated, too_high[0], too_high[1], too_low[0], too_low[1], bad_cover[0],
              bad_cover[1], exact_sum, float_sum, float_sum > 0 ? exact_sum / float_sum : 0.0);
  std::cout << "\n## The library's engines instantiated on inexact kernels\n\n"
            << "Each cell: the bound / invalid maximal sets (claims their reported motion does not satisfy, exactly) / "
               "unsound sets / missed exact maximal sets, or how the run failed "
               "(each run in a child process of its own; built with NDEBUG, so CGAL's assertions are off).\n\n| input |";
  for(std::size_t b = 2; b < number_of_baselines; ++b) std::cout << " " << baseline_names[b] << " |";
  std::cout << "\n|---|";
  for(std::size_t b = 2; b < number_of_baselines; ++b) std::cout << "---|";
  std::cout << "\n";
  for(const auto& row : kernel_rows) {
    std::cout << "|";
    for(const auto& cell : row) std::cout << " " << cell << " |";
    std::cout << "\n";
  }
  std::cout << "\nOver the " << total << " inputs (failed runs / wrong bound / with unsound sets):";
  for(std::size_t b = 2; b < number_of_baselines; ++b)
    std::cout << (b > 2 ? ";" : "") << " " << baseline_names[b] << " " << kernel_failed[b] << " / " << kernel_wrong_bound[b]
              << " / " << kernel_unsound[b];
  std::cout << ".\n";
  if(!figure.empty()) std::cout << "\nFigure: " << (figure_written ? figure : std::string("none (no invalid float set)")) << "\n";
  return 0;
}
