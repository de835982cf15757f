// SPDX-License-Identifier: GPL-3.0-or-later
// The exactness benchmark: where do the paper's floating-point computations give wrong or
// invalid lower bounds, and what does exactness cost?
//
//   exactness_benchmark DATA_DIR [--figure F.svg] [--concurrency-figure F.svg]
//   exactness_benchmark --input FILE.wkt [FILE.wkt ...]
//   exactness_benchmark --generate DIR
//
// For every input (bundled shapes, leaves, rectilinear combs and crenellated squares, nearly
// parallel edges, and the adversarial families of adversarial_inputs.h; each also translated by
// 1e6 and 1e9 and scaled by 1e-6, exactly; or the WKT files given with --input) it computes
// the exact bound (graphical method, line walk, strong model, K = 3) and runs every baseline of
// float_baselines.h in a child process of its own (so that a crash, an assertion or a hang is
// recorded as a result), then judges each baseline exactly: its bound against the exact one,
// its sets against the exact predicates, the exact maximal sets it missed. --generate writes the
// adversarial families' members as WKT files.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/IO/SVG.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <adversarial_inputs.h>
#include <float_baselines.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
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
  std::string family; ///< the summary's row
  Pair pair;
  std::optional<Point> concurrency = std::nullopt; ///< concurrent slits: the exact point q
};

const unsigned family_members = 10; // seeds 0 .. 9 of each adversarial family

// the adversarial families' members, untransformed
std::vector<Input> adversarial_inputs()
{
  std::vector<Input> out;
  for(unsigned seed = 0; seed < family_members; ++seed) {
    Point q;
    const CGAL::Polygon_2<K> a = B::concurrent_slits<K>(seed, &q);
    out.push_back({"concurrent slits " + std::to_string(seed), "concurrent slits", Pair(a), q});
  }
  for(unsigned seed = 0; seed < family_members; ++seed)
    out.push_back({"near-concurrent slits " + std::to_string(seed), "near-concurrent slits", Pair(B::near_concurrent_slits<K>(seed))});
  for(unsigned seed = 0; seed < family_members; ++seed)
    out.push_back({"parallel notches " + std::to_string(seed), "parallel notches", Pair(B::parallel_notches<K>(seed))});
  return out;
}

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
  const std::string shapes = "bundled shapes and regular families";
  for(const std::string name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"})
    base.push_back({name, shapes, SLB::read_interlocked_pair_wkt_file<K>(dir + "/" + name + ".wkt")});
  base.push_back({"leaves 5", shapes, Pair(SLB::generate_leaves_2<K>(5))});
  base.push_back({"leaves 12", shapes, Pair(SLB::generate_leaves_2<K>(12))});
  base.push_back({"comb 6", shapes, Pair(comb(6))});
  base.push_back({"crenellated 3", shapes, Pair(crenellated(3))});
  base.push_back({"slivers", shapes, Pair(slivers())});
  for(Input& in : adversarial_inputs()) base.push_back(std::move(in));
  std::vector<Input> out;
  const FT one(1), zero(0);
  for(const Input& in : base) {
    out.push_back(in);
    out.push_back({in.name + " +1e6", in.family, transformed(in.pair, one, SLB::parse_exact_number<FT>("1e6"))});
    out.push_back({in.name + " +1e9", in.family, transformed(in.pair, one, SLB::parse_exact_number<FT>("1e9"))});
    out.push_back({in.name + " x1e-6", in.family, transformed(in.pair, SLB::parse_exact_number<FT>("1e-6"), zero)});
  }
  return out;
}

// --input: the files as they are, each its own family
std::vector<Input> file_inputs(const std::vector<std::string>& files)
{
  std::vector<Input> out;
  for(const std::string& f : files) out.push_back({f, f, SLB::read_interlocked_pair_wkt_file<K>(f)});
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
                                "Twist_cone_arrangement_2<Epick>", "float_pairwise (orientation test)"};
const std::size_t number_of_baselines = 9;
const std::size_t first_engine = 2, end_engines = 8; // the library's engines on inexact kernels: [2, 8)
const std::size_t orientation_variant = 8;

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
  out.push_back(isolated([&] { return judged(exact, cd, [](const auto& c) { return B::float_pairwise<KD>(c, B::Float_sign::orientation); }); }));
  return out;
}

std::string verdict(const B::Judgement& j, std::size_t exact_lb)
{
  if(j.status != "ok") return j.status;
  std::string v = std::to_string(j.lower_bound);
  if(!j.optimal) v += " (bound)";
  v += j.lower_bound > exact_lb ? " **too high**" : j.lower_bound < exact_lb ? " too low" : " equal";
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

// The "too high" figure: the three tips' normal lines through the exact concurrency point q, the
// doubles float_pairwise computes for their pairwise intersections (read exactly, drawn relative
// to q at the scale of the rounding) and, for each, the tip whose constraint it violates exactly.
bool write_concurrency_figure(const std::string& file, const Input& in, const SLB::Lower_bound_2<K>& exact)
{
  typedef B::Double_kernel KD;
  const Point q = *in.concurrency;
  // the tips: concave contacts with a normal line through q; the sense of the rotation about q
  std::vector<std::pair<std::size_t, std::size_t>> tips; // (contact, normal)
  for(const auto& c : exact.contacts)
    for(std::size_t k = 0; c.kind == SLB::Contact_kind::concave && k < c.normals.size(); ++k)
      if(CGAL::collinear(q, c.point, c.point + c.normals[k])) tips.push_back({c.id, k});
  int sign = 0;
  for(std::size_t s = 0; s < exact.maximal_sets.size(); ++s)
    if(exact.maximal_motions[s].is_rotation() && exact.maximal_motions[s].center == q) sign = exact.maximal_motions[s].sign;
  if(tips.size() != 3 || sign == 0) return false;
  const auto cd = B::rounded_contacts<KD>(exact.contacts);
  struct Centre { double x, y; std::string text; };
  std::vector<Centre> centres;
  double reach = 0;
  const char* names[] = {"1", "2", "3"};
  for(std::size_t a = 0; a < 3; ++a)
    for(std::size_t b = a + 1; b < 3; ++b) {
      const auto& ca = cd[tips[a].first];
      const auto& cb = cd[tips[b].first];
      // as float_pairwise computes it
      const auto c = B::float_crossing<KD>(ca.point, ca.normals[tips[a].second], cb.point, cb.normals[tips[b].second]);
      if(!c) return false;
      const Point ce(FT(c->x()), FT(c->y()));
      const SLB::Motion_2<K> m = SLB::Motion_2<K>::rotation(ce, sign);
      const SLB::Bitset freed = B::float_feasible_set(cd, SLB::Motion_2<KD>::rotation(*c, sign), B::Float_sign::cross);
      std::string violated, believed;
      for(std::size_t t = 0; t < 3; ++t) {
        if(!SLB::is_feasible(exact.contacts[tips[t].first], m)) violated += std::string(violated.empty() ? "" : ", ") + names[t];
        if(!freed[tips[t].first]) believed += std::string(believed.empty() ? "" : ", ") + names[t];
      }
      Centre k{CGAL::to_double(ce.x() - q.x()), CGAL::to_double(ce.y() - q.y()), ""};
      char at[96];
      std::snprintf(at, sizeof at, "(%.17g, %.17g)", c->x(), c->y());
      k.text = std::string("L") + names[a] + " x L" + names[b] + " in doubles = " + at + ": does not free tip " +
               (violated.empty() ? std::string("-") : violated) + " (exactly), tip " + (believed.empty() ? std::string("-") : believed) +
               " (float_pairwise's test)";
      reach = (std::max)(reach, std::hypot(k.x, k.y));
      centres.push_back(k);
    }
  const double w = 2.2 * (reach > 0 ? reach : 1e-12);
  SLB::Svg_canvas svg(-w, -w, w, w, 860, 130);
  // the doubles near q: every point of the window whose coordinates are doubles
  const double qx = CGAL::to_double(q.x()), qy = CGAL::to_double(q.y());
  auto doubles_near = [&](double c, const FT& exact_c) {
    std::vector<double> out; // offsets from the exact coordinate
    double v = c;
    while(CGAL::to_double(FT(v) - exact_c) > -w && out.size() < 200) v = std::nextafter(v, -HUGE_VAL);
    for(; CGAL::to_double(FT(v) - exact_c) < w && out.size() < 200; v = std::nextafter(v, HUGE_VAL))
      if(CGAL::to_double(FT(v) - exact_c) > -w) out.push_back(CGAL::to_double(FT(v) - exact_c));
    return out;
  };
  const auto gx = doubles_near(qx, q.x()), gy = doubles_near(qy, q.y());
  if(gx.size() * gy.size() <= 2000)
    for(double x : gx)
      for(double y : gy) svg.circle(x, y, 1.6, "#9e9e9e");
  // a line through q in direction (dx, dy), clipped to the window (drawing only)
  auto clipped = [&](double dx, double dy, double& t0, double& t1) {
    t0 = -HUGE_VAL;
    t1 = HUGE_VAL;
    for(double d : {dx, dy})
      if(d != 0) {
        const double a = -w / d, b = w / d;
        t0 = (std::max)(t0, (std::min)(a, b));
        t1 = (std::min)(t1, (std::max)(a, b));
      }
  };
  const char* colors[] = {"#1565c0", "#2e7d32", "#6a1b9a"};
  for(std::size_t t = 0; t < 3; ++t) {
    const auto& c = exact.contacts[tips[t].first];
    const K::Vector_2& n = c.normals[tips[t].second];
    const double dx = CGAL::to_double(n.x()), dy = CGAL::to_double(n.y());
    double t0, t1;
    clipped(dx, dy, t0, t1);
    svg.line(t0 * dx, t0 * dy, t1 * dx, t1 * dy, colors[t], 2);
    // the side of the line where the rotation about a centre frees the tip (to first order), by
    // the exact predicate at a point beside q
    const K::Vector_2 side(-n.y(), n.x());
    const int s = SLB::constraint_sign<K>(c.point, n, SLB::Motion_2<K>::rotation(q + side, sign)) >= 0 ? 1 : -1;
    for(double f : {0.2, 0.8}) {
      const double u = t0 + f * (t1 - t0);
      svg.arrow(u * dx, u * dy, s * -dy, s * dx, 18, colors[t], 1.5);
    }
    const double u = t0 + 0.93 * (t1 - t0);
    svg.label((std::min)(svg.px(u * dx) + 8, 860.0 - 90), svg.py(u * dy) + 4, std::string("L") + names[t] + " (tip " + names[t] + ")", 13,
              colors[t], "bold");
  }
  svg.circle(0, 0, 5, "#111", "none", "q, exact (no double is q)");
  for(std::size_t i = 0; i < centres.size(); ++i) {
    std::string tag;
    for(std::size_t j = 0; j < centres.size(); ++j)
      if(centres[j].x == centres[i].x && centres[j].y == centres[i].y) tag += (tag.empty() ? "" : ",") + std::to_string(j + 1);
    svg.circle(centres[i].x, centres[i].y, 4.5, "#c62828", "#111", centres[i].text);
    svg.label(svg.px(centres[i].x) + 7, svg.py(centres[i].y) + 4, tag, 12, "#c62828", "bold");
  }
  char buf[320];
  std::snprintf(buf, sizeof buf, "%s: the tips' normal lines L1, L2, L3 meet exactly at q = (%s, %s)", in.name.c_str(),
                SLB::to_exact_string(q.x()).c_str(), SLB::to_exact_string(q.y()).c_str());
  svg.label(12, 20, buf, 13, "#111", "bold");
  std::snprintf(buf, sizeof buf, "arrows: the side of each line where the rotation frees its tip; only q frees all three. "
                "Window %.3g wide, about q.", 2 * w);
  svg.label(12, 38, buf, 12);
  for(std::size_t i = 0; i < centres.size(); ++i) svg.label(12, 56 + 16 * static_cast<double>(i), std::to_string(i + 1) + ": " + centres[i].text, 12, "#c62828");
  double x = svg.legend_entry(12, 118, "#111", "q, exact", true);
  x = svg.legend_entry(x, 118, "#c62828", "float_pairwise's centres (read exactly)", true);
  svg.legend_entry(x, 118, "#9e9e9e", "points with double coordinates", true);
  std::ofstream out(file);
  svg.write(out);
  return true;
}

struct Family_count
{
  std::string name;
  std::size_t inputs = 0, too_high[3] = {0, 0, 0}, too_low[3] = {0, 0, 0}, failed[3] = {0, 0, 0}; // pairwise, triangulated, orientation test
};

// The tables over `list`; false if an exact certificate does not check.
bool report(const std::vector<Input>& list, const std::string& figure, const std::string& concurrency_figure)
{
  bool figure_written = figure.empty(), concurrency_written = concurrency_figure.empty();
  std::vector<Family_count> families;
  auto family_count = [&](const std::string& name) -> Family_count& {
    for(auto& f : families)
      if(f.name == name) return f;
    families.push_back(Family_count{name});
    return families.back();
  };
  std::cout << "## The paper's floating-point baselines against the exact bound\n\n"
            << "Exact: graphical method (line walk), strong model, K = 3; seconds from the contact points to the certified "
               "bound. Per baseline: its bound (same set-cover engine; **too high** = not a lower bound at all), its cover "
               "sets that claim a contact their reported motion cannot free (judged exactly), its unsound sets (in no exact "
               "maximal set: no rigid motion frees them), the exact maximal sets it missed, its seconds (candidates, "
               "maximal sets and cover). Both write the rotation's sign test as the paper's cross product "
               "(p - c) x n; the last two columns: float_pairwise with the test written as CGAL::orientation(c, p, p + n), "
               "equal in real arithmetic (Float_sign in float_baselines.h). Invalid maximal sets in all: second table.\n\n"
            << "| input | contacts | exact LB | exact maximal sets | exact s | float_pairwise LB | invalid cover sets | unsound | missed | s "
               "| float_triangulated LB | invalid cover sets | unsound | missed | s | exact / float_pairwise time "
               "| float_pairwise, orientation test: LB | unsound |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::vector<std::string>> kernel_rows;
  std::size_t wrong_pairwise = 0, wrong_triangulated = 0, total = 0;
  std::size_t bad_cover[2] = {0, 0};
  std::vector<std::size_t> kernel_failed(number_of_baselines, 0), kernel_wrong_bound(number_of_baselines, 0),
                           kernel_unsound(number_of_baselines, 0);
  double exact_sum = 0, float_sum = 0;
  for(const Input& in : list) {
    SLB::Lower_bound_options o;
    o.cover = cover_options();
    const SLB::Lower_bound_2<K> exact = SLB::compute_lower_bound_2(in.pair, o);
    const std::string problem = SLB::verify_lower_bound_2(exact).problem;
    if(!problem.empty()) {
      std::cerr << in.name << ": exact certificate does not check: " << problem << "\n";
      return false;
    }
    const double exact_s = exact.timings.total - exact.timings.contacts;
    const auto js = run_baselines(exact);
    ++total;
    auto wrong = [&](const B::Judgement& j) {
      return j.status != "ok" || j.lower_bound != exact.lower_bound || j.invalid_cover > 0 || j.unsound_sets > 0 || j.missed > 0;
    };
    wrong_pairwise += wrong(js[0]);
    wrong_triangulated += wrong(js[1]);
    for(std::size_t b = 0; b < 2; ++b) bad_cover[b] += js[b].status == "ok" && js[b].invalid_cover > 0;
    char buf[1024];
    const B::Judgement& jo = js[orientation_variant];
    std::snprintf(buf, sizeof buf, "| %s | %zu | %zu | %zu | %.3f | %s | %zu | %zu | %zu | %.3f | %s | %zu | %zu | %zu | %.3f | %s | %s | %zu |",
                  in.name.c_str(), exact.contacts.size(), exact.lower_bound, exact.maximal_sets.size(), exact_s,
                  verdict(js[0], exact.lower_bound).c_str(), js[0].invalid_cover, js[0].unsound_sets, js[0].missed,
                  js[0].seconds, verdict(js[1], exact.lower_bound).c_str(), js[1].invalid_cover, js[1].unsound_sets,
                  js[1].missed, js[1].seconds,
                  js[0].status == "ok" && js[0].seconds > 0 ? (std::to_string(exact_s / js[0].seconds).substr(0, 5)).c_str() : "-",
                  verdict(jo, exact.lower_bound).c_str(), jo.unsound_sets);
    std::cout << buf << std::endl;
    if(js[0].status == "ok") { exact_sum += exact_s; float_sum += js[0].seconds; }
    std::vector<std::string> row{in.name};
    for(std::size_t b = first_engine; b < end_engines; ++b) {
      const auto& j = js[b];
      row.push_back(verdict(j, exact.lower_bound) +
                    (j.status == "ok" ? " / " + std::to_string(j.invalid_sets) + " / " + std::to_string(j.unsound_sets) + " / " +
                                            std::to_string(j.missed)
                                      : ""));
    }
    kernel_rows.push_back(row);
    Family_count& fc = family_count(in.family);
    ++fc.inputs;
    for(std::size_t b = 0; b < 3; ++b) {
      const B::Judgement& j = js[b < 2 ? b : orientation_variant];
      fc.too_high[b] += j.status == "ok" && j.lower_bound > exact.lower_bound;
      fc.too_low[b] += j.status == "ok" && j.lower_bound < exact.lower_bound;
      fc.failed[b] += j.status != "ok";
    }
    if(!concurrency_written && in.concurrency && js[0].status == "ok" && js[0].lower_bound > exact.lower_bound)
      concurrency_written = write_concurrency_figure(concurrency_figure, in, exact);
    for(std::size_t b = first_engine; b < end_engines; ++b) {
      kernel_failed[b] += js[b].status != "ok";
      kernel_wrong_bound[b] += js[b].status == "ok" && js[b].lower_bound != exact.lower_bound;
      kernel_unsound[b] += js[b].status == "ok" && js[b].unsound_sets > 0;
    }
    if(!figure_written && js[0].status == "ok" && js[0].invalid_sets > 0) figure_written = write_figure(figure, in, exact);
  }
  Family_count all; // the families' counts summed
  for(const auto& fc : families)
    for(std::size_t b = 0; b < 3; ++b) {
      all.too_high[b] += fc.too_high[b];
      all.too_low[b] += fc.too_low[b];
    }
  std::printf("\nInputs: %zu. Wrong somewhere (bound, invalid cover set, unsound or missed sets, or a failure): float_pairwise on "
              "%zu, float_triangulated on %zu. Bound too high (not a lower bound): float_pairwise on %zu, float_triangulated on %zu; "
              "too low: %zu and %zu. A cover set its motion does not free: %zu and %zu inputs. Sum of seconds where "
              "float_pairwise ran: exact %.3f, float_pairwise %.3f (ratio %.2f).\n",
              total, wrong_pairwise, wrong_triangulated, all.too_high[0], all.too_high[1], all.too_low[0], all.too_low[1], bad_cover[0],
              bad_cover[1], exact_sum, float_sum, float_sum > 0 ? exact_sum / float_sum : 0.0);
  std::cout << "\n## The library's engines instantiated on inexact kernels\n\n"
            << "Each cell: the bound / invalid maximal sets (claims their reported motion does not satisfy, exactly) / "
               "unsound sets / missed exact maximal sets, or how the run failed "
               "(each run in a child process of its own; built with NDEBUG, so CGAL's assertions are off).\n\n| input |";
  for(std::size_t b = first_engine; b < end_engines; ++b) std::cout << " " << baseline_names[b] << " |";
  std::cout << "\n|---|";
  for(std::size_t b = first_engine; b < end_engines; ++b) std::cout << "---|";
  std::cout << "\n";
  for(const auto& row : kernel_rows) {
    std::cout << "|";
    for(const auto& cell : row) std::cout << " " << cell << " |";
    std::cout << "\n";
  }
  std::cout << "\nOver the " << total << " inputs (failed runs / wrong bound / with unsound sets):";
  for(std::size_t b = first_engine; b < end_engines; ++b)
    std::cout << (b > first_engine ? ";" : "") << " " << baseline_names[b] << " " << kernel_failed[b] << " / " << kernel_wrong_bound[b]
              << " / " << kernel_unsound[b];
  std::cout << ".\n";
  bool grouped = false;
  for(const auto& fc : families) grouped = grouped || fc.inputs > 1;
  if(grouped) std::cout << "\n## By family\n\nHow often the number itself is wrong: per family of inputs (the adversarial ones with their "
               "translated and scaled copies), the inputs on which each baseline's bound is above the exact one (not a lower "
               "bound), below it, equal to it, or not computed (a failed run or a contact in no set).\n\n"
            << "| family | inputs | float_pairwise too high | too low | equal | failed | float_triangulated too high | too low | equal | failed "
               "| float_pairwise, orientation test: too high | too low | equal | failed |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const auto& fc : families) {
    if(!grouped) break;
    std::cout << "| " << fc.name << " | " << fc.inputs;
    for(std::size_t b = 0; b < 3; ++b)
      std::cout << " | " << fc.too_high[b] << " | " << fc.too_low[b] << " | " << fc.inputs - fc.too_high[b] - fc.too_low[b] - fc.failed[b]
                << " | " << fc.failed[b];
    std::cout << " |\n";
  }
  if(!figure.empty()) std::cout << "\nFigure: " << (figure_written ? figure : std::string("none (no invalid float set)")) << "\n";
  if(!concurrency_figure.empty())
    std::cout << "Figure: " << (concurrency_written ? concurrency_figure : std::string("none (no concurrent slits input too high)")) << "\n";
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string usage = "usage: exactness_benchmark DATA_DIR [--figure F.svg] [--concurrency-figure F.svg]\n"
                            "       exactness_benchmark --input FILE.wkt [FILE.wkt ...]\n"
                            "       exactness_benchmark --generate DIR\n";
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if(args.size() >= 2 && args[0] == "--input") return report(file_inputs({args.begin() + 1, args.end()}), "", "") ? 0 : 3;
    if(args.size() == 2 && args[0] == "--generate") {
      std::filesystem::create_directories(args[1]);
      for(const Input& in : adversarial_inputs()) {
        std::string name = in.name;
        for(char& c : name) if(c == ' ' || c == '-') c = '_';
        const std::string path = args[1] + "/" + name + ".wkt";
        std::ofstream out(path);
        SLB::write_interlocked_pair_wkt(out, in.pair);
        out << "\n";
        if(!out) { std::cerr << "cannot write " << path << "\n"; return 1; }
        std::cout << path << "\n";
      }
      return 0;
    }
    if(args.empty() || args[0].rfind("--", 0) == 0) { std::cerr << usage; return 2; }
    std::string figure, concurrency_figure;
    for(std::size_t i = 1; i < args.size(); ++i) {
      if(i + 1 < args.size() && args[i] == "--figure") figure = args[++i];
      else if(i + 1 < args.size() && args[i] == "--concurrency-figure") concurrency_figure = args[++i];
      else { std::cerr << usage; return 2; }
    }
    return report(inputs(args[0]), figure, concurrency_figure) ? 0 : 3;
  } catch(const std::exception& e) {
    std::cerr << "exactness_benchmark: " << e.what() << "\n";
    return 1;
  }
}
