// SPDX-License-Identifier: GPL-3.0-or-later
// divsep: the command line of the divsep CGAL add-on. `divsep --help` and `divsep COMMAND --help`
// describe every command and option; the manual's page "The divsep command line"
// (doc/divsep.txt) has the synopsis and the exit codes: 0 success, 1 invalid input or an invalid
// plan (verify), 2 usage error, 3 internal error, 4 a limit stopped the run before anything was
// proven.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2.h>
#include <CGAL/Separation_lower_bound_2.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <iterator>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace po = boost::program_options;
namespace SLB = CGAL::Separation_lower_bound_2;
namespace DP = CGAL::Disassembly_planning_2;
typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT FT;

namespace {

const char* const version_text = "divsep 0.1.0 (CGAL " CGAL_STR(CGAL_VERSION) ")";

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// A limit of the user's (--time-limit, --max-memory) stopped the run before anything was proven.
struct Limit_reached : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

typedef std::chrono::steady_clock Clock;

// the words of `lower-bound --engine` (and of its report)
const std::pair<const char*, SLB::Candidate_engine> engine_words[] = {
  {"lines", SLB::Candidate_engine::line_walk},
  {"arrangement", SLB::Candidate_engine::arrangement},
  {"cones", SLB::Candidate_engine::cone_arrangement},
  {"pairs", SLB::Candidate_engine::null_space}};

const char* engine_word(SLB::Candidate_engine e)
{
  for(const auto& w : engine_words)
    if(w.second == e) return w.first;
  return "?";
}
const Clock::time_point program_start = Clock::now();

double elapsed() { return std::chrono::duration<double>(Clock::now() - program_start).count(); }

// The resident memory of this process in MiB (Linux /proc; 0 where it cannot be read).
double resident_mib()
{
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if(!f) return 0;
  long pages = 0, resident = 0;
  const int got = std::fscanf(f, "%ld %ld", &pages, &resident);
  std::fclose(f);
  return got == 2 ? static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0;
}

// Progress on stderr (when it is a terminal and not --quiet, for runs past two seconds, at most
// twice a second, on one line) and the memory limit, for the library's monitor callbacks.
class Monitor
{
public:
  Monitor(bool show, double max_mib) : m_show(show && isatty(2)), m_max_mib(max_mib) {}

  // false when the memory limit is reached (then `over_memory()` says so)
  bool operator()(const char* phase, double fraction)
  {
    const double t = elapsed();
    if(t - m_last < 0.05) return true;
    m_last = t;
    if(m_max_mib > 0 && resident_mib() > m_max_mib) {
      m_over_memory = true;
      return false;
    }
    if(m_show && t > 2 && t - m_shown >= 0.5) {
      m_shown = t;
      std::fprintf(stderr, "\rdivsep: %s %3.0f%% (%.1f s)   ", phase, 100 * fraction, t);
      std::fflush(stderr);
      m_dirty = true;
    }
    return true;
  }

  void phase(const char* what)
  {
    if(m_show && elapsed() > 2) {
      std::fprintf(stderr, "\rdivsep: %s (%.1f s)             ", what, elapsed());
      std::fflush(stderr);
      m_dirty = true;
    }
  }

  void done()
  {
    if(m_dirty) std::fprintf(stderr, "\r%60s\r", "");
    m_dirty = false;
  }

  bool over_memory() const { return m_over_memory; }

private:
  bool m_show;
  double m_max_mib;
  double m_last = -1, m_shown = 0;
  bool m_dirty = false, m_over_memory = false;
};

const char* const main_help =
  "divsep: how many pieces must a divisible polygon B be cut into to be separated from an\n"
  "interlocked atomic polygon A? Exact arithmetic throughout.\n"
  "\n"
  "Usage: divsep COMMAND [ARGS] [OPTIONS]      (divsep COMMAND --help for details)\n"
  "\n"
  "Commands:\n"
  "  info IN.wkt            the instance: A, B, contact segments and classified contact points,\n"
  "                         as exact rationals; optional SVG figure and JSON\n"
  "  lower-bound IN.wkt     a proven lower bound on the number of pieces of B, with its\n"
  "                         certificate (cover sets and their motions), checked exactly\n"
  "  upper-bound IN.wkt     an upper bound: B cut into pieces and a translational disassembly\n"
  "                         plan that separates them, verified exactly (divsep-plan-1)\n"
  "  generate leaves N      WKT of the paper's Theorem 3 shape with N notches\n"
  "  verify IN.wkt PLAN     checks a disassembly plan (divsep-plan-1) exactly: exit 0 iff valid\n"
  "\n"
  "Input: WKT POLYGON (A; B is the square box around A minus A) or MULTIPOLYGON (A, then B with\n"
  "holes). Decimals are read exactly (0.1 is 1/10); n/d rationals are accepted too.\n"
  "Exit codes: 0 success; 1 invalid input, or a plan that is not valid (verify); 2 usage error;\n"
  "3 internal error (a result whose own check fails: please report it); 4 a limit\n"
  "(--time-limit, --max-memory) stopped the run before anything was proven.\n";

// Parses the options of one command; throws Usage_error for anything po rejects.
po::variables_map parse(const std::vector<std::string>& args, const po::options_description& visible,
                        const po::options_description& hidden, const po::positional_options_description& pos)
{
  po::options_description all;
  all.add(visible).add(hidden);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
    po::notify(vm);
  } catch(const po::error& e) {
    throw Usage_error(e.what());
  }
  return vm;
}

std::ofstream open_output(const std::string& path)
{
  const std::filesystem::path p(path);
  std::error_code ec;
  if(p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  if(!out) throw SLB::Invalid_input("cannot write '" + path + "'");
  return out;
}

SLB::Vertex_model vertex_model_of(const std::string& s)
{
  if(s == "strong") return SLB::Vertex_model::strong;
  if(s == "paper") return SLB::Vertex_model::paper;
  if(s == "split") return SLB::Vertex_model::split;
  throw Usage_error("--vertex-model must be 'strong', 'paper' or 'split', not '" + s + "'");
}

FT margin_of(const po::variables_map& vm)
{
  if(!vm.count("margin")) return SLB::Interlocked_pair_2<K>::default_margin();
  FT m;
  try {
    m = SLB::parse_exact_number<FT>(vm["margin"].as<std::string>());
  } catch(const SLB::Invalid_input& e) {
    throw Usage_error(std::string("--margin: ") + e.what());
  }
  if(!(m > 0)) throw Usage_error("--margin must be positive");
  return m;
}

// The options every command reading an instance shares.
void add_instance_options(po::options_description& opts)
{
  opts.add_options()
    ("points-per-edge,k", po::value<int>()->default_value(3), "points sampled per contact segment (K >= 2)")
    ("vertex-model", po::value<std::string>()->default_value("strong"), "vertex points: strong | paper | split (see the README)")
    ("margin", po::value<std::string>(), "relative margin of the default box (POLYGON input), exact; default 1/10");
}

std::size_t points_per_edge_of(const po::variables_map& vm)
{
  const int k = vm["points-per-edge"].as<int>();
  if(k < 2) throw Usage_error("--points-per-edge must be at least 2");
  return static_cast<std::size_t>(k);
}

// Parses a command taking one input file; empty when --help was asked (and printed).
std::optional<po::variables_map> parse_with_input(const std::vector<std::string>& args, const po::options_description& opts,
                                                  const std::string& command)
{
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>(), "input file");
  po::positional_options_description pos;
  pos.add("input", 1);
  po::variables_map vm = parse(args, opts, hidden, pos);
  if(vm.count("help")) { std::cout << opts << "\n"; return std::nullopt; }
  if(!vm.count("input")) throw Usage_error(command + " needs an input file (divsep " + command + " --help)");
  return vm;
}

std::string point_text(const K::Point_2& p)
{
  return "(" + SLB::to_exact_string(p.x()) + ", " + SLB::to_exact_string(p.y()) + ")";
}

int command_info(const std::vector<std::string>& args)
{
  po::options_description opts("divsep info IN.wkt [options]\n\n"
    "Reads an instance exactly, validates it, and prints A, B, the contact segments\n"
    "(the 1-dimensional parts of the boundary of A touching B), isolated contact points, and\n"
    "the sampled contact points by kind (edge / convex / concave), all as exact rationals.\n\nOptions");
  opts.add_options()
    ("help,h", "this help")
    ("svg", po::value<std::string>(), "write an SVG figure of the instance to this file")
    ("json", po::value<std::string>(), "write the instance and its contacts as JSON (format divsep-info-1)")
    ("list", "also print every contact segment and contact point");
  add_instance_options(opts);
  const std::optional<po::variables_map> parsed = parse_with_input(args, opts, "info");
  if(!parsed) return 0;
  const po::variables_map& vm = *parsed;
  const std::size_t k = points_per_edge_of(vm);
  const SLB::Vertex_model model = vertex_model_of(vm["vertex-model"].as<std::string>());
  const std::string input = vm["input"].as<std::string>();

  const SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(input, margin_of(vm));
  const auto points = SLB::sample_contact_points(pair, k, model);
  std::size_t by_kind[3] = {0, 0, 0};
  for(const auto& c : points) ++by_kind[static_cast<int>(c.kind)];

  const auto& a = pair.atomic();
  const auto& b = pair.divisible();
  std::cout << "instance: " << input << "\n";
  std::cout << "atomic A: " << a.size() << " vertices, area " << SLB::to_exact_string(a.area()) << "\n";
  std::cout << "divisible B: outer ring " << b.outer_boundary().size() << " vertices, " << b.number_of_holes()
            << " hole(s), area " << SLB::to_exact_string(pair.divisible_area());
  if(pair.has_default_divisible())
    std::cout << " (B = square box around A minus A, margin " << SLB::to_exact_string(pair.margin()) << ")";
  std::cout << "\n";
  std::cout << "contact segments: " << pair.contacts().segments.size()
            << ", isolated contact points: " << pair.contacts().points.size() << "\n";
  std::cout << "contact points (K = " << k << ", vertex model " << SLB::to_string(model) << "): " << points.size()
            << " = " << by_kind[0] << " edge + " << by_kind[1] << " convex + " << by_kind[2] << " concave\n";
  if(vm.count("list")) {
    for(const auto& s : pair.contacts().segments)
      std::cout << "  segment on edge " << s.edge << ": " << point_text(s.segment.source()) << " -> "
                << point_text(s.segment.target()) << "\n";
    for(const auto& c : pair.contacts().points)
      std::cout << "  isolated contact " << point_text(c.point)
                << (c.vertex ? " at vertex " + std::to_string(*c.vertex) : " on edge " + std::to_string(c.edge)) << "\n";
    for(const auto& c : points) {
      std::cout << "  point " << c.id << " " << SLB::to_string(c.kind) << " " << point_text(c.point) << " normals";
      for(const auto& n : c.normals) std::cout << " " << point_text(K::Point_2(n.x(), n.y()));
      std::cout << "\n";
    }
  }
  if(vm.count("svg")) {
    const std::string path = vm["svg"].as<std::string>();
    std::ofstream out = open_output(path);
    SLB::write_instance_svg(out, pair, points, std::filesystem::path(input).filename().string() + ": " +
                            std::to_string(points.size()) + " contact points, K = " + std::to_string(k) +
                            ", " + SLB::to_string(model) + " vertex model");
    std::cout << "figure: " << path << "\n";
  }
  if(vm.count("json")) {
    namespace J = SLB::JSON;
    const std::string path = vm["json"].as<std::string>();
    std::ofstream out = open_output(path);
    out << "{\n  \"format\": \"divsep-info-1\",\n  \"input\": " << J::quote(input) << ",\n"
        << "  \"atomic\": " << J::ring(a.container()) << ",\n"
        << "  \"divisible\": {\"outer\": " << J::ring(b.outer_boundary().container()) << ", \"holes\": [";
    for(auto h = b.holes_begin(); h != b.holes_end(); ++h) out << (h == b.holes_begin() ? "" : ",") << J::ring(h->container());
    out << "]},\n  \"default_divisible\": " << (pair.has_default_divisible() ? "true" : "false") << ",\n"
        << "  \"areas\": {\"atomic\": " << J::number(a.area()) << ", \"divisible\": " << J::number(pair.divisible_area())
        << "},\n  \"contact_segments\": [";
    for(std::size_t i = 0; i < pair.contacts().segments.size(); ++i) {
      const auto& s = pair.contacts().segments[i];
      out << (i ? "," : "") << "\n    {\"edge\": " << s.edge << ", \"from\": " << J::pair(s.segment.source())
          << ", \"to\": " << J::pair(s.segment.target()) << "}";
    }
    out << "\n  ],\n  \"isolated_contacts\": [";
    for(std::size_t i = 0; i < pair.contacts().points.size(); ++i) {
      const auto& c = pair.contacts().points[i];
      out << (i ? "," : "") << "\n    {\"point\": " << J::pair(c.point) << ", \"vertex\": "
          << (c.vertex ? std::to_string(*c.vertex) : "null") << "}";
    }
    out << "\n  ],\n  \"vertex_model\": " << J::quote(SLB::to_string(model)) << ",\n  \"points_per_edge\": " << k
        << ",\n  \"contacts\": ";
    J::write_contacts(out, points);
    out << "\n}\n";
    std::cout << "json: " << path << "\n";
  }
  return 0;
}

int command_lower_bound(const std::vector<std::string>& args)
{
  po::options_description opts("divsep lower-bound IN.wkt [options]\n\n"
    "A lower bound on the number of pieces B must be cut into (paper Section II, exactly):\n"
    "contact points, the candidate motions (graphical: vertices of the arrangement of the normal\n"
    "lines; algebraic: vertices of the arrangement of great circles m.u = 0 on the sphere of\n"
    "twists), the feasible set of each, the maximal sets, then minimum set cover. Both methods\n"
    "give the same maximal sets. The certificate (each cover set with its motion) is re-checked\n"
    "exactly before anything is printed.\n\nOptions");
  opts.add_options()
    ("help,h", "this help")
    ("method", po::value<std::string>()->default_value("graphical"), "graphical (normal lines) | algebraic (cones of twists)")
    ("cover", po::value<std::string>()->default_value("exact"), "exact | lp | greedy")
    ("time-limit", po::value<double>()->default_value(600), "seconds for the whole run, certificate check included: the candidate phase stops "
                                                              "(nothing proven: exit 4), the cover gets 60% of what is left, then the best proven bound")
    ("max-memory", po::value<double>(), "MiB of resident memory for the candidate phase; beyond, the run stops (exit 4)")
    ("quiet,q", "no progress line on stderr (shown only when stderr is a terminal)")
    ("threads", po::value<std::size_t>()->default_value(0), "threads of the line walk (engine lines); 0: one per core. The output is the same for any number")
    ("max-contacts", po::value<long long>(), "use only this many of the sampled contacts, evenly spaced along A (a valid bound, "
                                                "possibly below that of all the contacts; the output says so)")
    ("grow-contacts", "start from a subset (--max-contacts, default 1000) and add the contacts its cover's motions do not free, "
                      "until they free every one: the bound is then the minimum of all the contacts")
    ("grow-neighbours", po::value<long long>(), "with --grow-contacts: the sampled contacts on each side along A that join the subset "
                                                 "with each contact left (default 24)")
    ("all-contacts", "never grow a subset unasked: without this, above 3000 sampled contacts the run grows one as --grow-contacts "
                     "does (the same bound when it proves it, else all the contacts at once follow)")
    ("with-lp", "with --cover exact: also certify the LP bound when the search proves the optimum")
    ("no-reduction", "solve the cover as it is, without leaving out dominated contacts and sets first")
    ("check", po::value<std::string>()->default_value("auto"), "certificate check: full (every membership of every maximal set) | bound "
                                                               "(the memberships the bound rests on) | auto (full up to 2^27 memberships, else bound)")
    ("engine", po::value<std::string>(), "candidates; graphical: lines (default, line by line) | arrangement (CGAL Arrangement_2); "
                                         "algebraic: cones (default, CGAL arrangement on the sphere) | pairs (the paper's null spaces of row pairs, slow)")
    ("json", po::value<std::string>(), "write the result (format divsep-lower-bound-1)")
    ("all-sets", "with --json: also list every maximal set with its motion")
    ("svg", po::value<std::string>(), "write a figure of the cover (sets, centres, directions)")
    ("arrangement-svg", po::value<std::string>(), "write a figure of the normal-line arrangement")
    ("sphere-svg", po::value<std::string>(), "write a figure of the cone arrangement on the sphere of twists");
  add_instance_options(opts);
  const std::optional<po::variables_map> parsed = parse_with_input(args, opts, "lower-bound");
  if(!parsed) return 0;
  const po::variables_map& vm = *parsed;
  const std::string method = vm["method"].as<std::string>();
  if(method != "graphical" && method != "algebraic") throw Usage_error("--method must be 'graphical' or 'algebraic', not '" + method + "'");
  SLB::Lower_bound_options o;
  o.vertex_model = vertex_model_of(vm["vertex-model"].as<std::string>());
  o.points_per_edge = points_per_edge_of(vm);
  const std::string cover = vm["cover"].as<std::string>();
  if(cover == "exact") o.cover.solver = SLB::Set_cover::Solver::exact;
  else if(cover == "lp") o.cover.solver = SLB::Set_cover::Solver::lp;
  else if(cover == "greedy") o.cover.solver = SLB::Set_cover::Solver::greedy;
  else throw Usage_error("--cover must be exact, lp or greedy, not '" + cover + "'");
  o.cover.time_limit_seconds = vm["time-limit"].as<double>();
  o.cover.always_lp = vm.count("with-lp") > 0;
  o.cover.reduce = vm.count("no-reduction") == 0;
  if(vm.count("max-contacts")) {
    const long long m = vm["max-contacts"].as<long long>();
    if(m < 1) throw Usage_error("--max-contacts must be at least 1");
    o.max_contacts = static_cast<std::size_t>(m);
  }
  o.grow_contacts = vm.count("grow-contacts") > 0;
  if(vm.count("all-contacts")) {
    if(o.grow_contacts || o.max_contacts) throw Usage_error("--all-contacts excludes --grow-contacts and --max-contacts");
    o.grow_above = 0;
  }
  if(vm.count("grow-neighbours")) {
    const long long g = vm["grow-neighbours"].as<long long>();
    if(g < 0) throw Usage_error("--grow-neighbours must be at least 0");
    if(!o.grow_contacts) throw Usage_error("--grow-neighbours needs --grow-contacts");
    o.grow_neighbours = static_cast<std::size_t>(g);
  }
  o.threads = vm["threads"].as<std::size_t>();
  if(o.threads > 1024) throw Usage_error("--threads must be at most 1024");
  const std::string engine = vm.count("engine") ? vm["engine"].as<std::string>() : (method == "graphical" ? "lines" : "cones");
  const auto named = std::find_if(std::begin(engine_words), std::end(engine_words), [&](const auto& w) { return engine == w.first; });
  if(named == std::end(engine_words)) throw Usage_error("--engine must be lines, arrangement, cones or pairs, not '" + engine + "'");
  o.engine = named->second;
  if(method != SLB::method_of(o.engine))
    throw Usage_error("--engine " + engine + " belongs to the " + SLB::method_of(o.engine) + " method, not to --method " + method);
  if(!(o.cover.time_limit_seconds >= 0) || !(o.cover.time_limit_seconds < 1e9)) throw Usage_error("--time-limit must be >= 0 (and below 1e9)");
  const std::string check_word = vm["check"].as<std::string>();
  if(check_word != "full" && check_word != "bound" && check_word != "auto") throw Usage_error("--check must be full, bound or auto, not '" + check_word + "'");
  const double max_memory = vm.count("max-memory") ? vm["max-memory"].as<double>() : 0;
  if(vm.count("max-memory") && !(max_memory > 0)) throw Usage_error("--max-memory must be positive (MiB)");
  const Clock::time_point deadline =
    program_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.cover.time_limit_seconds));
  o.deadline = deadline;
  Monitor monitor(vm.count("quiet") == 0, max_memory);
  o.monitor = [&](const char* phase, double f) { return monitor(phase, f); };
  const std::string input = vm["input"].as<std::string>();

  const SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(input, margin_of(vm));
  std::cerr << "divsep: computing the lower bound of " << input << " ...\n";
  SLB::Lower_bound_2<K> r = SLB::compute_lower_bound_2(pair, o);
  monitor.done();
  if(!r.complete)
    throw Limit_reached(std::string(monitor.over_memory() ? "the memory limit (--max-memory)" : "the time limit (--time-limit)") + " stopped the " +
                        r.stopped_in + " phase after " + std::to_string(elapsed()) + " s, " + std::to_string(r.contacts.size()) +
                        " contacts: nothing is proven");
  monitor.phase("checking the certificate");
  const SLB::Check_scope scope = check_word == "full" || (check_word == "auto" && double(r.maximal_sets.size()) * double(r.contacts.size()) <= std::ldexp(1.0, 27))
                                   ? SLB::Check_scope::everything : SLB::Check_scope::what_the_bound_rests_on;
  const SLB::Lower_bound_verdict check = SLB::verify_lower_bound_2(r, deadline, scope);
  monitor.done();
  if(!check.valid) {
    if(check.stopped) throw Limit_reached(check.problem + " (" + std::to_string(elapsed()) + " s)");
    std::cerr << "divsep: internal error: the certificate does not check: " << check.problem << "\n";
    return 3;
  }
  if(!check.complete) { // only what the checked contacts prove is claimed
    r.lower_bound = check.bound;
    if(check.bound < r.cover.cover.size()) r.cover.optimal = r.frees_all_sampled = false;
    if(r.cover.search_bound > check.bound) r.cover.search_bound = 0;
  }
  std::cout << "instance: " << input << "\n"
            << "method: " << r.method << " (engine " << engine_word(r.engine) << "), vertex model " << SLB::to_string(r.vertex_model) << ", K = " << r.points_per_edge << "\n"
            << "contact points: " << r.contacts.size() << ", normal lines: " << r.lines
            << ", arrangement vertices: " << r.arrangement_vertices << "\n"
            << "candidate motions: " << r.candidate_motions << ", maximal sets: " << r.maximal_sets.size() << "\n";
  if(!r.sampled_ids.empty()) {
    std::cout << "contact subset: " << r.contacts.size() << " of the " << r.contacts_sampled << " sampled contacts"
              << (o.grow_contacts || r.grown_automatically
                    ? ", " + std::to_string(r.contact_rounds) + (r.contact_rounds == 1 ? " round" : " rounds") +
                        (r.grown_automatically ? " (grown unasked above " + std::to_string(o.grow_above) + " contacts; --all-contacts: all at once)"
                                               : std::string(" (--grow-contacts)"))
                    : std::string(", evenly spaced (--max-contacts)"));
    if(r.frees_all_sampled)
      std::cout << ": the cover's motions free all " << r.contacts_sampled << ", so the bound is the minimum cover of them all\n";
    else
      std::cout << ": the bound holds, but rests on these alone\n";
  }
  if(!r.cover.kernel.empty())
    std::cout << (r.cover.solver.compare(0, 4, "core") == 0 ? "core: " : "reduced: ") << r.cover.kernel.size()
              << (r.cover.solver.compare(0, 4, "core") == 0 ? " contacts (the bound rests on them), " : " contacts (the others dominated), ")
              << r.cover.reduced_sets << " sets, " << r.cover.reduction_rounds << " rounds\n";
  std::cout
            << "lower bound: " << r.lower_bound << (r.cover.optimal ? " (exact minimum cover" : " (proven bound, cover not proven minimum")
            << ", solver " << r.cover.solver << (r.cover.timed_out ? ", time limit reached" : "") << ")\n"
            << "bounds: exact " << (r.cover.optimal ? std::to_string(r.cover.cover.size()) : "-")
            << ", lp_dual " << (r.cover.has_lp ? std::to_string(r.cover.lp_bound) : "-")
            << ", search " << (r.cover.search_bound ? std::to_string(r.cover.search_bound) : "-")
            << ", independent contacts " << r.cover.independent.size() << ", greedy_over_H " << r.cover.greedy_over_H
            << " (greedy cover " << r.cover.greedy_size << ")\n";
  const std::size_t listed = r.cover.cover.size() > 12 ? 10 : r.cover.cover.size();
  for(std::size_t i = 0; i < listed; ++i) {
    const auto& m = r.maximal_motions[r.cover.cover[i]];
    std::cout << "  set " << i + 1 << ": " << r.maximal_sets[r.cover.cover[i]].count() << " contacts, ";
    if(m.is_rotation()) std::cout << (m.sign > 0 ? "ccw" : "cw") << " rotation about " << point_text(m.center) << "\n";
    else std::cout << "translation along " << point_text(K::Point_2(m.direction.x(), m.direction.y())) << "\n";
  }
  if(listed < r.cover.cover.size())
    std::cout << "  ... and " << r.cover.cover.size() - listed << " more sets (--json lists them all)\n";
  if(check.complete) std::cout << "certificate: checked exactly (" << check.timings.total << " s)\n";
  else if(!check.stopped)
    std::cout << "certificate: checked exactly on the " << check.contacts_checked << " contacts the bound rests on (of " << r.contacts.size()
              << "; the cover's sets on all of them); --check full re-checks every membership\n";
  else
    std::cout << "certificate: checked exactly on the " << check.contacts_checked << " contacts the bound rests on ("
              << (r.cover.kernel.empty() ? "LP dual support, independent contacts" : "the reduced instance's") << ") of "
              << r.contacts.size() << "; the time limit stopped the check of the others, so only that bound is claimed\n";
  std::cout
            << "seconds: " << r.timings.total << " (contacts " << r.timings.contacts << ", arrangement " << r.timings.arrangement
            << ", candidates " << r.timings.candidates << ", cover " << r.timings.cover << " of which reduction " << r.cover.timings.reduction << ")\n";
  const std::string name = std::filesystem::path(input).filename().string();
  if(vm.count("json")) {
    std::ofstream out = open_output(vm["json"].as<std::string>());
    SLB::write_lower_bound_json(out, r, vm.count("all-sets") > 0, &check);
    std::cout << "json: " << vm["json"].as<std::string>() << "\n";
  }
  if(vm.count("svg")) {
    std::ofstream out = open_output(vm["svg"].as<std::string>());
    SLB::write_lower_bound_svg(out, pair, r, name + ": B needs at least " + std::to_string(r.lower_bound) + " pieces");
    std::cout << "figure: " << vm["svg"].as<std::string>() << "\n";
  }
  if(vm.count("arrangement-svg")) {
    SLB::Normal_line_arrangement_2<K> arr(r.contacts);
    std::ofstream out = open_output(vm["arrangement-svg"].as<std::string>());
    SLB::write_arrangement_svg(out, pair, arr, r.contacts, name);
    std::cout << "figure: " << vm["arrangement-svg"].as<std::string>() << "\n";
  }
  if(vm.count("sphere-svg")) {
    std::ofstream out = open_output(vm["sphere-svg"].as<std::string>());
    SLB::write_sphere_svg(out, pair, r, name + ": the sphere of twists");
    std::cout << "figure: " << vm["sphere-svg"].as<std::string>() << "\n";
  }
  return 0;
}

int command_generate(const std::vector<std::string>& args)
{
  po::options_description opts("divsep generate leaves N [options]\n\n"
    "Writes the WKT POLYGON of the paper's Theorem 3 family: N narrow notches around the unit\n"
    "circle, every notch tip a concave vertex exactly on the circle (finite decimals), the\n"
    "other vertices exact 6-decimal points. Surrounded by material, B needs >= N pieces.\n\nOptions");
  opts.add_options()
    ("help,h", "this help")
    ("opening", po::value<double>()->default_value(0), "notch opening in degrees, in (0, 360/N); 0: 180/N")
    ("depth", po::value<double>()->default_value(1.5), "notch depth (the tips are on the unit circle)")
    ("output,o", po::value<std::string>(), "write to this file instead of standard output");
  po::options_description hidden;
  hidden.add_options()("family", po::value<std::string>(), "")("n", po::value<int>(), "");
  po::positional_options_description pos;
  pos.add("family", 1).add("n", 1);
  const po::variables_map vm = parse(args, opts, hidden, pos);
  if(vm.count("help")) { std::cout << opts << "\n"; return 0; }
  if(!vm.count("family")) throw Usage_error("generate needs a family: divsep generate leaves N");
  if(vm["family"].as<std::string>() != "leaves")
    throw Usage_error("unknown family '" + vm["family"].as<std::string>() + "' (known: leaves)");
  if(!vm.count("n")) throw Usage_error("generate leaves needs the number of notches N");
  SLB::Leaves_options lo;
  lo.opening_degrees = vm["opening"].as<double>();
  lo.depth = vm["depth"].as<double>();
  const int n = vm["n"].as<int>();
  if(n < 2 || n > 1000) throw Usage_error("N must be between 2 and 1000");
  CGAL::Polygon_2<K> p;
  try {
    p = SLB::generate_leaves_2<K>(n, lo);
  } catch(const SLB::Invalid_input& e) {
    throw Usage_error(e.what()); // only the parameters can be wrong here
  }
  std::ostringstream wkt;
  SLB::write_polygon_wkt(wkt, p);
  if(vm.count("output")) {
    std::ofstream out = open_output(vm["output"].as<std::string>());
    out << wkt.str() << "\n";
  } else {
    std::cout << wkt.str() << "\n";
  }
  return 0;
}

int command_upper_bound(const std::vector<std::string>& args)
{
  po::options_description opts("divsep upper-bound IN.wkt [options]\n\n"
    "An upper bound on the number of pieces of B, with its certificate: a complete translational\n"
    "disassembly plan (paper Section III, Algorithm 1, exactly): box - A cut into convex polygons,\n"
    "their transit squares, a grid per polygon (its width the smallest transit square on its way\n"
    "out), components = grid cells x full polygons, emptied breadth first from the exit.\n"
    "Grouping: paper (Algorithm 2: cells of the paper's single grid move in 4-connected groups,\n"
    "out along a cardinal direction or into cells cleared before and on as what cleared them);\n"
    "peel (the material that can leave along a direction without meeting A leaves first, one\n"
    "piece per connected region, greedily over a set of directions; then grouped cells for the\n"
    "rest if that makes fewer pieces); paths (peel, then path peeling: the largest region that\n"
    "follows an exact escape path of several moves leaves as one piece, greedily, for at most\n"
    "--path-seconds; then cell escapes: convex cells of what is left, halved until each has a\n"
    "way out among A, leave one after another, for at most --path-seconds more); the grid plan\n"
    "takes what is left; best (the default) keeps the plan with the fewest pieces.\n"
    "An A of more than --simplify-above vertices is planned among a simpler polygon containing\n"
    "it (within --simplify times the box side of A), the slivers between the two carried along\n"
    "by the pieces next to them, sent after them, or planned by cell escapes and the grid.\n"
    "The plan is verified exactly (as by divsep verify) before anything is printed.\n\nOptions");
  opts.add_options()
    ("help,h", "this help")
    ("json", po::value<std::string>(), "write the plan (format divsep-plan-1)")
    ("svg", po::value<std::string>(), "write a figure of the pieces (paper Fig. 10)")
    ("decomposition-svg", po::value<std::string>(), "write a figure of the convex polygons and transit squares (Fig. 7-8)")
    ("animate", po::value<std::string>(), "write an SVG animation (SMIL) of the plan, for a web browser")
    ("grouping", po::value<std::string>()->default_value("best"), "none (one piece per grid component) | paper (grouped grid cells, Algorithm 2) | peel (directional peeling, then grouped cells, then the grid) | paths (peel with path peeling before the grid) | best (none, paper, peel and paths; fewest pieces)")
    ("path-seconds", po::value<double>()->default_value(5), "with --grouping paths or best: path peeling ends after S seconds, keeping its pieces, and so do the cell escapes after it (the plan then depends on the machine's speed; 0: neither)")
    ("bands-beside-peels", "with --grouping paths or best: the path stage starts with the bands beside the straight peels' narrow regions among its candidates (fewer pieces on some shapes, more on others)")
    ("peel-restarts", po::value<long>()->default_value(8), "where the greedy peeling takes all of B: run it again from each of the N next best first peels, keep a run that takes all of B in fewer pieces (0: never)")
    ("threads", po::value<long>()->default_value(0), "threads of the path peeling, the merging, the grid plan's components, the grouped cells and --grouping best (0: one per hardware thread; 1: none); the plan does not depend on it where --path-seconds does not end a stage")
    ("simplify-above", po::value<long>()->default_value(400), "plan among the outer simplification of A when A has more than N vertices (0: never)")
    ("simplify", po::value<double>()->default_value(0.001), "the tolerance of that simplification, relative to the box side (greater than 0, at most 0.05)")
    ("box-margin", po::value<std::string>()->default_value("0"), "relative margin of the plan's square box around A and B, exact")
    ("time-limit", po::value<double>(), "seconds for the whole run, verification included; with --grouping best the other groupings get half of what the plan without grouping leaves; nothing verified in time: exit 4")
    ("no-merge", "keep the triangles (no Hertel-Mehlhorn merge into larger convex polygons)")
    ("lattice", po::value<long>()->default_value(0), "Steiner points in the convex decomposition: a square lattice of N cells across the box, its points away from A and B (0: none; at most 2048)");
  add_instance_options(opts);
  const std::optional<po::variables_map> parsed = parse_with_input(args, opts, "upper-bound");
  if(!parsed) return 0;
  const po::variables_map& vm = *parsed;
  DP::Upper_bound_options<K> o;
  try {
    o.margin = SLB::parse_exact_number<FT>(vm["box-margin"].as<std::string>());
  } catch(const SLB::Invalid_input& e) {
    throw Usage_error(std::string("--box-margin: ") + e.what());
  }
  if(o.margin < 0) throw Usage_error("--box-margin must not be negative");
  o.merge = vm.count("no-merge") == 0;
  const long lattice = vm["lattice"].as<long>();
  if(lattice < 0 || lattice > 2048) throw Usage_error("--lattice must be between 0 and 2048");
  o.lattice = static_cast<std::size_t>(lattice);
  const std::string grouping = vm["grouping"].as<std::string>();
  if(grouping == "none") o.grouping = DP::Grouping::none;
  else if(grouping == "paper") o.grouping = DP::Grouping::paper;
  else if(grouping == "peel") o.grouping = DP::Grouping::peel;
  else if(grouping == "paths") o.grouping = DP::Grouping::paths;
  else if(grouping == "best") o.grouping = DP::Grouping::best;
  else throw Usage_error("--grouping must be none, paper, peel, paths or best, not '" + grouping + "'");
  o.path_seconds = vm["path-seconds"].as<double>();
  if(!(o.path_seconds >= 0) || !(o.path_seconds < 1e9)) throw Usage_error("--path-seconds must be >= 0 (and below 1e9)");
  o.bands_beside_peels = vm.count("bands-beside-peels") > 0;
  const long restarts = vm["peel-restarts"].as<long>();
  if(restarts < 0 || restarts > 1000) throw Usage_error("--peel-restarts must be between 0 and 1000");
  o.peel_restarts = static_cast<std::size_t>(restarts);
  const long threads = vm["threads"].as<long>();
  if(threads < 0 || threads > 256) throw Usage_error("--threads must be between 0 and 256");
  o.threads = static_cast<std::size_t>(threads);
  const long above = vm["simplify-above"].as<long>();
  if(above < 0) throw Usage_error("--simplify-above must not be negative");
  o.simplify_above = static_cast<std::size_t>(above);
  o.simplify_tolerance = vm["simplify"].as<double>();
  if(!(o.simplify_tolerance > 0) || !(o.simplify_tolerance <= 0.05)) throw Usage_error("--simplify must be greater than 0 and at most 0.05");
  if(vm.count("time-limit")) {
    const double limit = vm["time-limit"].as<double>();
    if(!(limit >= 0) || !(limit < 1e9)) throw Usage_error("--time-limit must be >= 0 (and below 1e9)");
    o.deadline = program_start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
  }
  const std::string input = vm["input"].as<std::string>();
  const SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(input, margin_of(vm));
  DP::check_planning_range_2(DP::planning_box_2(pair, o.margin));
  std::cerr << "divsep: planning the disassembly of " << input << " ...\n";
  const DP::Upper_bound_2<K> r = DP::upper_bound_2(pair, o);
  const auto [narrowest, widest] = r.width_range();
  std::size_t full = 0;
  for(const auto& c : r.decomposition.cells) full += c.full ? 1 : 0;
  auto w_text = [](const FT& w) { return SLB::to_exact_string(w) + " (~" + std::to_string(CGAL::to_double(w)) + ")"; };
  const auto& s = r.timings;
  const bool grid = !r.decomposition.cells.empty(); // else the stages before the grid plan took everything
  std::cout << "instance: " << input << "\n";
  if(grid)
    std::cout << "convex polygons: " << r.decomposition.cells.size() << " (" << full << " full, from " << r.decomposition.triangles
              << " triangles), transit squares: " << r.transit_squares.size() << " (both ways, and to the exit)\n"
              << "grid widths: " << w_text(narrowest) << " to " << w_text(widest)
              << (r.cell_width != 0 ? " (the paper's single grid, shared with the grouped cells)\n" : " (one grid per polygon; the paper's single grid: " + w_text(r.grid.width) + ")\n");
  else
    std::cout << "grid: none (nothing was left for the grid plan)\n";
  if(r.simplified_vertices != 0)
    std::cout << "simplified A: " << pair.atomic().size() << " -> " << r.simplified_vertices << " vertices (the plan below made among it); slivers between: "
              << r.sliver_triangles << " triangles, " << r.slivers_carried << " carried along, " << r.sliver_regions
              << " pieces sent after those next to them, the rest by cell escapes and the grid\n";
  std::cout << "pieces per stage:";
  if(r.grouping == DP::Grouping::peel || r.grouping == DP::Grouping::paths) {
    std::cout << " peeling " << r.peel_regions << " (in " << r.peels.size() << " peels, directions";
    for(std::size_t k = 0; k < r.peels.size(); ++k)
      std::cout << " " << point_text(CGAL::ORIGIN + r.peels[k]) << " x" << r.peel_region_counts[k];
    std::cout << "),";
  }
  if(r.grouping == DP::Grouping::paths || r.cell_regions != 0) std::cout << " path peeling " << r.path_regions << ", cell escapes " << r.cell_regions << ",";
  if(r.simplified_vertices != 0) std::cout << " slivers sent after " << r.sliver_regions << ",";
  if(r.cell_width != 0) {
    std::cout << " grouped cells " << r.grid_groups << " (" << r.grid_cells << " cells in " << r.grid_rounds.size() << " rounds: ";
    const char* names[4] = {"+x", "+y", "-x", "-y"};
    for(std::size_t k = 0; k < r.grid_rounds.size(); ++k) {
      const auto& g = r.grid_rounds[k];
      std::cout << (k ? ", " : "") << g.regions << " " << names[g.direction];
      if(g.steps == 0) std::cout << " out";
      else std::cout << " " << g.steps << " then follow";
    }
    std::cout << "),";
  }
  std::cout << " grid components " << r.components();
  if(r.cell_width == 0) std::cout << " (" << r.components_in_squares << " inside transit squares)";
  std::cout << "\n";
  std::cout << "grouping: " << DP::to_string(r.grouping);
  if(!r.tried.empty()) {
    std::cout << " (pieces:";
    if(r.tried.front().first != DP::Grouping::none) std::cout << " none: grid too fine;";
    for(const auto& t : r.tried) std::cout << " " << DP::to_string(t.first) << " " << t.second;
    std::cout << ")";
  }
  if(r.path_stopped) std::cout << "; path peeling ended at --path-seconds";
  if(r.cells_stopped) std::cout << "; cell escapes ended at --path-seconds";
  for(DP::Grouping g : r.skipped) std::cout << "; " << DP::to_string(g) << " not tried or not finished (--time-limit)";
  if(r.truncated) std::cout << "; rounds of grouped cells or merges ended early (--time-limit)";
  std::cout << "\n"
            << "upper bound: " << r.pieces() << " pieces, " << r.moves() << " moves\n"
            << "verified: " << (r.verification.valid ? "yes" : "no") << " (" << r.verification.timings.total << " s)\n"
            << "seconds: peeling " << s.peeling << ", path peeling " << s.path_peeling << ", cell escapes " << s.cell_escapes << ", grouping " << s.grouping << ", merging " << s.merging << ", simplification " << s.simplification << ", decomposition " << s.decomposition << ", transit squares " << s.transit_squares << ", grid " << s.grid
            << ", components " << s.components << ", plan " << s.plan << ", verification " << s.verification << ", total " << s.total << "\n";
  const std::string name = std::filesystem::path(input).stem().string();
  if(vm.count("json")) {
    auto f = open_output(vm["json"].as<std::string>());
    DP::write_plan_json(f, r.plan);
  }
  if(vm.count("svg")) {
    auto f = open_output(vm["svg"].as<std::string>());
    DP::write_pieces_svg(f, r.plan, name + ": upper bound " + std::to_string(r.pieces()) + " pieces",
                         std::to_string(r.moves()) + " moves, verified exactly" +
                           (grid ? "; grid widths ~" + std::to_string(CGAL::to_double(narrowest)) + " to ~" + std::to_string(CGAL::to_double(widest))
                                 : std::string()) +
                           "; lines: multi-move paths");
  }
  if(vm.count("decomposition-svg")) {
    auto f = open_output(vm["decomposition-svg"].as<std::string>());
    DP::write_decomposition_svg(f, pair, r.plan.box, r.decomposition, r.transit_squares, &r.grid, name + ": convex polygons and transit squares");
  }
  if(vm.count("animate")) {
    auto f = open_output(vm["animate"].as<std::string>());
    DP::write_plan_animation_svg(f, r.plan, name + ": the plan, " + std::to_string(r.pieces()) + " pieces");
  }
  return 0;
}

} // namespace

int command_verify(const std::vector<std::string>& args)
{
  po::options_description opts("divsep verify IN.wkt PLAN.json\n\n"
    "Checks a disassembly plan (format divsep-plan-1) exactly, independently of how it was made:\n"
    "the plan is for the instance IN, its pieces tile B with convex parts, every move sweeps\n"
    "clear of A and of the pieces still present, and every piece leaves the box. Exit 0 iff the\n"
    "plan is valid; otherwise exit 1 and the first violation.\n\nOptions");
  opts.add_options()("help,h", "this help");
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>(), "instance")("plan", po::value<std::string>(), "plan");
  po::positional_options_description pos;
  pos.add("input", 1).add("plan", 1);
  const po::variables_map vm = parse(args, opts, hidden, pos);
  if(vm.count("help")) { std::cout << opts << "\n"; return 0; }
  if(!vm.count("input") || !vm.count("plan")) throw Usage_error("verify needs an instance and a plan (divsep verify --help)");
  const std::string input = vm["input"].as<std::string>(), plan_file = vm["plan"].as<std::string>();
  const SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(input);
  const DP::Plan_2<K> plan = DP::read_plan_json_file<K>(plan_file);
  if(!DP::is_plan_for(plan, pair)) throw SLB::Invalid_input("the plan " + plan_file + " is not for " + input + ": its A or B differs");
  const DP::Plan_verdict v = DP::verify_plan_2(plan);
  std::cout << "instance: " << input << "\nplan: " << plan_file << "\npieces: " << v.pieces << ", parts: " << v.parts
            << ", moves: " << v.moves << "\nvalid: " << (v.valid ? "yes" : "no") << " (" << v.timings.total << " s)\n";
  if(!v.valid) {
    std::cerr << "divsep: the plan is not valid: " << v.problem << "\n";
    return 1;
  }
  return 0;
}

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if(args.empty()) { std::cerr << main_help; return 2; }
    const std::string command = args.front();
    args.erase(args.begin());
    if(command == "--help" || command == "-h" || command == "help") { std::cout << main_help; return 0; }
    if(command == "--version") { std::cout << version_text << "\n"; return 0; }
    if(command == "info") return command_info(args);
    if(command == "lower-bound") return command_lower_bound(args);
    if(command == "generate") return command_generate(args);
    if(command == "upper-bound") return command_upper_bound(args);
    if(command == "verify") return command_verify(args);
    throw Usage_error("unknown command '" + command + "' (divsep --help lists the commands)");
  } catch(const Usage_error& e) {
    std::cerr << "divsep: usage error: " << e.what() << "\n";
    return 2;
  } catch(const SLB::Invalid_input& e) {
    std::cerr << "divsep: invalid input: " << e.what() << "\n";
    return 1;
  } catch(const Limit_reached& e) {
    std::cerr << "divsep: limit reached: " << e.what() << "\n";
    return 4;
  } catch(const DP::Time_limit_reached& e) {
    std::cerr << "divsep: limit reached: " << e.what() << " (--time-limit)\n";
    return 4;
  } catch(const std::length_error& e) {
    std::cerr << "divsep: cannot plan: " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "divsep: internal error: " << e.what() << "\n";
    return 3;
  }
}
