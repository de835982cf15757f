// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the input model of package 1: exact numbers, WKT, validation, contacts, sampling,
// classification and the Theorem 3 generator. Expected values are derived by hand or by
// independent computations in this file, never copied from the code under test.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/IO/JSON.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_2 Point;
typedef K::Vector_2 Vector;
namespace SLB = CGAL::Separation_lower_bound_2;
typedef SLB::Interlocked_pair_2<K> Pair;

namespace {

FT q(long n, long d = 1) { return FT(static_cast<int>(n)) / FT(static_cast<int>(d)); }

FT num(const std::string& s) { return SLB::parse_exact_number<FT>(s); }

// The message of the Invalid_input thrown by f, or "" if none was thrown.
template <class F>
std::string error_of(F f)
{
  try {
    f();
  } catch(const SLB::Invalid_input& e) {
    return e.what();
  }
  return "";
}

std::string read_error(const std::string& wkt) { return error_of([&] { SLB::read_interlocked_pair_wkt<K>(wkt); }); }

std::string file_text(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::map<SLB::Contact_kind, int> kinds(const std::vector<SLB::Contact_point_2<K>>& pts)
{
  std::map<SLB::Contact_kind, int> m{{SLB::Contact_kind::edge, 0}, {SLB::Contact_kind::convex, 0}, {SLB::Contact_kind::concave, 0}};
  for(const auto& c : pts) ++m[c.kind];
  return m;
}

// Independent count of the convex, concave and straight vertices of the first ring in a WKT
// text, read with a plain parser of its own (decimal numbers only) and exact orientation.
struct Turns { int convex = 0, concave = 0, straight = 0, vertices = 0; };
Turns count_turns(const std::string& wkt)
{
  const std::size_t b = wkt.find_first_of("0123456789-.");
  const std::size_t e = wkt.find(')', b);
  std::stringstream ss(wkt.substr(b, e - b));
  std::vector<Point> pts;
  std::string tok;
  while(std::getline(ss, tok, ',')) {
    std::stringstream ps(tok);
    std::string x, y;
    ps >> x >> y;
    pts.push_back(Point(num(x), num(y)));
  }
  if(pts.front() == pts.back()) pts.pop_back();
  K::FT area2 = 0;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    const Point& r = pts[(i + 1) % pts.size()];
    area2 += p.x() * r.y() - r.x() * p.y();
  }
  Turns t;
  t.vertices = static_cast<int>(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) {
    CGAL::Orientation o = CGAL::orientation(pts[(i + pts.size() - 1) % pts.size()], pts[i], pts[(i + 1) % pts.size()]);
    if(area2 < 0) o = -o; // clockwise input
    if(o == CGAL::LEFT_TURN) ++t.convex;
    else if(o == CGAL::RIGHT_TURN) ++t.concave;
    else ++t.straight;
  }
  return t;
}

} // namespace

// ---------------------------------------------------------------------------------------------
TEST_CASE("parse_exact_number: decimals are exact", "[numbers]")
{
  CHECK(num("0.1") == q(1, 10));
  CHECK(num("-2.5E-3") == q(-1, 400));
  CHECK(num("1.5e-3") == q(3, 2000));
  CHECK(num("1e-1") == q(1, 10));
  CHECK(num("2.5e3") == q(2500));
  CHECK(num(".5") == q(1, 2));
  CHECK(num("5.") == q(5));
  CHECK(num("+3") == q(3));
  CHECK(num("-0") == q(0));
  CHECK(num("000123.4500") == q(24690, 200));
  CHECK(num("1/10") == q(1, 10));
  CHECK(num("-3/7") == q(-3, 7));
  CHECK(num("6/4") == q(3, 2));
  CHECK(num("1E+2") == q(100));
  // 0.1 + 0.2 == 0.3 exactly, unlike in double
  CHECK(num("0.1") + num("0.2") == num("0.3"));
  // long mantissas are exact: 123456789012345678901234567890.5 = 246913578024691357802469135781/2
  CHECK(SLB::to_exact_string(num("123456789012345678901234567890.5")) == "246913578024691357802469135781/2");
  // limits: 10^1000 is accepted in magnitude and resolution, beyond is refused
  CHECK(num("1e1000") * num("1e-1000") == q(1));
  CHECK(num("1000e-1003") == num("1e-1000"));
}

TEST_CASE("parse_exact_number: bad numbers are refused with a message", "[numbers][bad-input]")
{
  for(const char* s : {"nan", "NaN", "-nan", "inf", "-Inf", "infinity", "+INFINITY"})
    CHECK_THAT(error_of([&] { num(s); }), Catch::Contains("not a finite number"));
  CHECK_THAT(error_of([] { num("1e999999999"); }), Catch::Contains("absurd exponent"));
  CHECK_THAT(error_of([] { num("1e-99999999999999"); }), Catch::Contains("absurd exponent"));
  CHECK_THAT(error_of([] { num("1e1001"); }), Catch::Contains("out of range"));
  CHECK_THAT(error_of([] { num("1e-1001"); }), Catch::Contains("out of range"));
  CHECK_THAT(error_of([] { num(std::string(100001, '1')); }), Catch::Contains("longer than"));
  // every value within the limits reads back from what the writers make of it
  for(const char* t : {"1e1000", "-1e-1000", "9.99e999", "1/3", "123456789e-1000"}) {
    const FT v = num(t);
    CHECK(num(SLB::to_exact_string(v)) == v);
    CHECK(num(SLB::to_wkt_number(v)) == v);
  }
  // written out in full, any length up to the limit reads back: 2^-3000 (3000 decimal places),
  // a 1363-digit integer (found by the fuzzer: n/d took it, its integer form was refused)
  FT tiny = 1;
  for(int i = 0; i < 3000; ++i) tiny /= 2;
  REQUIRE(SLB::to_decimal_string(tiny));
  CHECK(num(*SLB::to_decimal_string(tiny)) == tiny);
  CHECK(num(SLB::to_wkt_number(tiny)) == tiny);
  const FT big = num("78" + std::string(1362, '0') + "/8");
  CHECK(num(SLB::to_exact_string(big)) == big);
  CHECK(num(SLB::to_wkt_number(big)) == big);
  CHECK(num("1" + std::string(1001, '0')) == num("1e1000") * 10); // in full, beyond 1e1000
  CHECK_THAT(error_of([] { num("10e1000"); }), Catch::Contains("out of range")); // by an exponent, refused
  CHECK_THAT(error_of([] { num("1/0"); }), Catch::Contains("zero denominator"));
  for(const char* s : {"", "1.2.3", "e5", "1e", "--1", "0x10", "1/", "/2", "1/2/3", ".", "-", "1e+", "12a", "1.5/2"})
    CHECK_FALSE(error_of([&] { num(s); }).empty());
}

TEST_CASE("exact number output", "[numbers]")
{
  CHECK(SLB::to_exact_string(q(-3, 7)) == "-3/7");
  CHECK(SLB::to_exact_string(q(12)) == "12");
  CHECK(*SLB::to_decimal_string(q(1, 400)) == "0.0025");
  CHECK(*SLB::to_decimal_string(q(-1, 400)) == "-0.0025");
  CHECK(*SLB::to_decimal_string(q(1, 8)) == "0.125");
  CHECK(*SLB::to_decimal_string(q(12)) == "12");
  CHECK(*SLB::to_decimal_string(q(-120)) == "-120");
  CHECK(*SLB::to_decimal_string(q(0)) == "0");
  CHECK(*SLB::to_decimal_string(q(7, 5)) == "1.4");
  CHECK_FALSE(SLB::to_decimal_string(q(1, 3)).has_value());
  CHECK(SLB::to_wkt_number(q(1, 3)) == "1/3");
  for(FT x : {q(1, 3), q(-22, 7), q(1, 1024), q(123456, 625), num("1e-30"), num("-98765.4321")})
    CHECK(num(SLB::to_wkt_number(x)) == x);
  // the inexact kernels read the same text, rounded once
  CHECK(SLB::parse_exact_number<double>("0.1") == 0.1);
  CHECK(SLB::parse_exact_number<double>("-2.5E-3") == -0.0025);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("WKT: POLYGON gives A and the default box", "[wkt]")
{
  // clockwise input with a repeated vertex and the closing point
  Pair p = SLB::read_interlocked_pair_wkt<K>("POLYGON((0 0, 0 0.1, 2 0.1, 2 0.1, 2 0, 0 0))");
  REQUIRE(p.atomic().size() == 4);
  CHECK(p.atomic().is_counterclockwise_oriented());
  bool has_exact_tenth = false;
  for(const Point& v : p.atomic().vertices()) has_exact_tenth |= (v.y() == q(1, 10));
  CHECK(has_exact_tenth);
  CHECK(p.has_default_divisible());
  // box: centred on A's bounding box [0,2]x[0,1/10], side (1 + 2/10) * 2 = 12/5
  const auto& box = p.divisible().outer_boundary();
  REQUIRE(box.size() == 4);
  CHECK(box.is_counterclockwise_oriented());
  CHECK(box.bbox().xmax() - box.bbox().xmin() == Approx(2.4));
  CHECK(box.vertex(0) == Point(q(1) - q(6, 5), q(1, 20) - q(6, 5)));
  CHECK(box.vertex(2) == Point(q(1) + q(6, 5), q(1, 20) + q(6, 5)));
  REQUIRE(p.divisible().number_of_holes() == 1);
  CHECK(p.divisible().holes_begin()->is_clockwise_oriented());
  CHECK(p.divisible_area() == q(12, 5) * q(12, 5) - q(2) * q(1, 10));
  // every edge of A is in contact
  CHECK(p.contacts().segments.size() == 4);
  CHECK(p.contacts().points.empty());
  // a custom margin
  Pair m = SLB::read_interlocked_pair_wkt<K>("POLYGON((0 0, 1 0, 1 1, 0 1))", q(1, 2));
  CHECK(m.divisible().outer_boundary().vertex(0) == Point(q(-1, 2), q(-1, 2)));
  CHECK_THAT(error_of([] { Pair(CGAL::Polygon_2<K>(), q(1)); }), Catch::Contains("fewer than 3"));
}

TEST_CASE("WKT: unclosed rings, spacing, case and a trailing semicolon are accepted", "[wkt]")
{
  Pair p = SLB::read_interlocked_pair_wkt<K>("  polygon ( ( 0 0 ,1 0,1 1 ,0 1 ) ) ;\n");
  CHECK(p.atomic().size() == 4);
  Pair r = SLB::read_interlocked_pair_wkt<K>("POLYGON((0 0, 1/3 0, 1/3 1/7, 0 1/7, 0 0))");
  CHECK(r.atomic().vertex(2) == Point(q(1, 3), q(1, 7)));
}

TEST_CASE("WKT: MULTIPOLYGON gives A and B with holes; writing and reading back is exact", "[wkt]")
{
  const std::string text =
    "MULTIPOLYGON(((1 1, 2 1, 2 2, 1 2, 1 1)), ((0 0, 10 0, 10 10, 0 10, 0 0), (1 1, 1 2, 2 2, 2 1, 1 1),"
    " (5 5, 5 6, 6 6, 6 5, 5 5)))";
  Pair p = SLB::read_interlocked_pair_wkt<K>(text);
  CHECK_FALSE(p.has_default_divisible());
  CHECK(p.divisible().number_of_holes() == 2);
  CHECK(p.divisible_area() == q(100 - 1 - 1));
  CHECK(p.contacts().segments.size() == 4); // the second hole does not touch A
  std::ostringstream os;
  SLB::write_interlocked_pair_wkt(os, p);
  Pair back = SLB::read_interlocked_pair_wkt<K>(os.str());
  CHECK(back.atomic() == p.atomic());
  CHECK(back.divisible().outer_boundary() == p.divisible().outer_boundary());
  CHECK(back.divisible().number_of_holes() == 2);
  // a MULTIPOLYGON of one polygon is A alone
  Pair one = SLB::read_interlocked_pair_wkt<K>("MULTIPOLYGON(((0 0, 1 0, 1 1, 0 0)))");
  CHECK(one.has_default_divisible());
}

TEST_CASE("WKT and validation: every bad input gets its one-line message", "[wkt][bad-input]")
{
  struct Case { std::string wkt; const char* message; };
  const std::vector<Case> cases = {
    {"", "empty input"},
    {"   \n\t ", "empty input"},
    {"POLYGON((0 0, 1 0, 0.5 0.5, 1 1, 0 1, 0.5 0.5, 0 0))", "not simple"},     // touches itself at a vertex
    {"POLYGON((0 0, 2 2, 2 0, 0 2, 0 0))", "not simple: edges 0 and 2 intersect at (1, 1)"},
    {"POLYGON((0 0, 2 0, 2 2, 1 0.0, 0 2, 0 0))", "not simple"},              // a vertex touching an edge
    {"POLYGON((0 0, 2 0, 1 0, 1 1, 0 0))", "doubles back"},                    // a spike
    {"POLYGON((0 0, 1 0, 0 0))", "fewer than 3 distinct vertices (2)"},
    {"POLYGON((0 0, 0 0, 0 0, 0 0))", "fewer than 3 distinct vertices (1)"},
    {"POLYGON((0 0, 1 1, 3 3, 0 0))", "zero area"},
    {"POLYGON((0 0, 1 0, NaN 1, 0 0))", "not a finite number"},
    {"POLYGON((0 0, 1 0, 1 -inf, 0 0))", "not a finite number"},
    {"POLYGON((0 0, 1 0, 1 1e999999999, 0 0))", "absurd exponent"},
    {"POLYGON((0 0, 1 0 1, 1, 0 0))", "expected ',' or ')' after the point"},
    {"POLYGON((0 0, 1 0, 1 1", "truncated"},
    {"POLYGON((0 0, 1 0, 1 1, 0 0)", "truncated"},
    {"POLYGON(0 0, 1 0, 1 1, 0 0)", "expected '('"},
    {"POLYGON((0 0, 1 0, 1 , 0 0))", "expected a number"},
    {"POLYGON((0 0, 1 0, 1 1.2.3, 0 0))", "malformed number"},
    {"POLYGON((0 0, 1 0, 1 1, 0 0)) x", "unexpected text after the geometry"},
    {"POLYGON EMPTY", "EMPTY"},
    {"POLYGON Z((0 0 0, 1 0 0, 1 1 0, 0 0 0))", "not supported"},
    {"POINT(1 2)", "expected POLYGON or MULTIPOLYGON, found 'POINT'"},
    {"((0 0, 1 0, 1 1))", "expected POLYGON or MULTIPOLYGON"},
    {"POLYGON((0 0,\x01 1 0, 1 1))", "not WKT text: byte 0x1"},
    {"\x89PNG\r\n", "not WKT text: byte 0x89 at offset 0"},
    {"MULTIPOLYGON(((0 0,2 0,2 2,0 2,0 0)),((1 0,3 0,3 2,1 2,1 0)))", "overlap in area"},
    {"MULTIPOLYGON(((0 0,4 0,4 4,0 4,0 0)),((1 1,2 1,2 2,1 2,1 1)))", "overlap in area"},  // B inside A
    {"MULTIPOLYGON(((1 1,2 1,2 2,1 2,1 1)),((0 0,4 0,4 4,0 4,0 0)))", "overlap in area"},  // A inside B, no hole
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((0 0,1 0,1 1,0 1,0 0)))", "overlap in area"},  // B = A
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((3 0,4 0,4 1,3 1,3 0)))", "does not touch A"},
    {"MULTIPOLYGON(((1 1,2 1,2 2,1 2,1 1)),((0 0,9 0,9 9,0 9,0 0),(0.5 0.5,0.5 3,3 3,3 0.5,0.5 0.5)))", "does not touch A"},
    {"MULTIPOLYGON(((0 0,4 0,4 4,0 4,0 0),(1 1,1 2,2 2,2 1,1 1)),((4 0,5 0,5 4,4 4,4 0)))", "A has holes"},
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 0)),((1 0,2 0,2 1,1 0)),((2 0,3 0,3 1,2 0)))", "has 3 polygons"},
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((1 0,9 0,9 9,1 9,1 0),(20 20,21 20,21 21,20 21,20 20)))", "hole 1 of B lies outside"},
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((1 0,9 0,9 9,1 9,1 0),(1 5,2 5,2 6,1 5)))", "hole 1 of B touches or crosses the outer ring"},
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((1 0,9 0,9 9,1 9,1 0),(2 2,8 2,8 8,2 8,2 2),(3 3,4 3,4 4,3 4,3 3)))", "lies inside hole 1"},
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((1 0,9 0,9 9,1 9,1 0),(2 2,5 2,5 5,2 5,2 2),(4 4,6 4,6 6,4 6,4 4)))", "hole 2 of B touches or crosses hole 1"},
    {"MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((1 0,3 0,1 2,3 2,1 0)))", "the outer ring of B is not simple"},
    {"MULTIPOLYGON EMPTY", "EMPTY"},
    {"MULTIPOLYGON((0 0,1 0,1 1,0 0))", "expected '('"},
  };
  for(const Case& c : cases) {
    INFO("input: " << c.wkt);
    const std::string e = read_error(c.wkt);
    CHECK_THAT(e, Catch::Contains(c.message));
    CHECK(e.find('\n') == std::string::npos);
  }
  // syntax errors carry line and column
  CHECK_THAT(read_error("POLYGON((0 0,\n 1 0,\n 1 x, 0 0))"), Catch::Contains("line 3, column 4"));
}

TEST_CASE("files: missing file and the bundled bad inputs", "[wkt][bad-input]")
{
  CHECK_THAT(error_of([] { SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_TEST_DATA "/does_not_exist.wkt"); }),
             Catch::Contains("cannot open"));
  int n = 0;
  for(const auto& entry : std::filesystem::directory_iterator(DIVSEP_TEST_DATA "/bad")) {
    INFO(entry.path());
    const std::string e = error_of([&] { SLB::read_interlocked_pair_wkt_file<K>(entry.path().string()); });
    CHECK_FALSE(e.empty());
    CHECK(e.find('\n') == std::string::npos);
    ++n;
  }
  CHECK(n >= 20);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("contacts: B covering part of one edge", "[contacts]")
{
  // A = [0,2]^2; B = [2,3]x[1,5] lies against the upper half of A's right edge (edge 1)
  Pair p = SLB::read_interlocked_pair_wkt<K>("MULTIPOLYGON(((0 0,2 0,2 2,0 2,0 0)),((2 1,3 1,3 5,2 5,2 1)))");
  REQUIRE(p.contacts().segments.size() == 1);
  const auto& s = p.contacts().segments[0];
  CHECK(s.edge == 1);
  CHECK(s.t0 == q(1, 2));
  CHECK(s.t1 == q(1));
  CHECK(s.segment == K::Segment_2(Point(2, 1), Point(2, 2)));
  CHECK(p.contacts().points.empty());
  for(SLB::Vertex_model model : {SLB::Vertex_model::strong, SLB::Vertex_model::paper}) {
    const auto pts = SLB::sample_contact_points(p, 3, model);
    REQUIRE(pts.size() == 3);
    CHECK(pts[0].point == Point(2, 1));
    CHECK(pts[1].point == Point(2, q(3, 2)));
    CHECK(pts[2].point == Point(2, 2));
    for(const auto& c : pts) {
      CHECK(c.kind == SLB::Contact_kind::edge); // the vertex (2,2): only its lower edge is in contact
      REQUIRE(c.normals.size() == 1);
      CHECK(c.normals[0] == Vector(2, 0));
    }
    CHECK(pts[2].vertex == std::optional<std::size_t>(2));
  }
  const auto pts5 = SLB::sample_contact_points(p, 5, SLB::Vertex_model::strong);
  REQUIRE(pts5.size() == 5);
  CHECK(pts5[1].point == Point(2, q(5, 4)));
  CHECK_THAT(error_of([&] { SLB::sample_contact_points(p, 1, SLB::Vertex_model::strong); }), Catch::Contains("at least 2"));
}

TEST_CASE("contacts: a cradle under A, collinear B edges merge into one contact segment", "[contacts]")
{
  // A = [0,4]x[0,2]. B is a U-shaped cradle: it lies along A's bottom (as two collinear edges
  // split at (2,0)) and along the lower halves of both sides.
  const std::string text =
    "MULTIPOLYGON(((0 0,4 0,4 2,0 2,0 0)),((-1 -1,5 -1,5 1,4 1,4 0,2 0,0 0,0 1,-1 1,-1 -1)))";
  Pair p = SLB::read_interlocked_pair_wkt<K>(text);
  REQUIRE(p.contacts().segments.size() == 3);
  CHECK(p.contacts().segments[0].segment == K::Segment_2(Point(0, 0), Point(4, 0)));
  CHECK(p.contacts().segments[1].segment == K::Segment_2(Point(4, 0), Point(4, 1)));
  CHECK(p.contacts().segments[2].segment == K::Segment_2(Point(0, 1), Point(0, 0)));
  // strong: both bottom corners are convex vertices with B along both edges: 2 points each
  auto strong = SLB::sample_contact_points(p, 3, SLB::Vertex_model::strong);
  auto k = kinds(strong);
  // corners (0,0),(4,0): 2 each; ends (4,1),(0,1); midpoints (2,0),(4,1/2),(0,1/2)
  CHECK(strong.size() == 9);
  CHECK(k[SLB::Contact_kind::edge] == 9);
  auto paper = SLB::sample_contact_points(p, 3, SLB::Vertex_model::paper);
  k = kinds(paper);
  CHECK(paper.size() == 7);
  CHECK(k[SLB::Contact_kind::convex] == 2);
  for(const auto& c : paper)
    if(c.kind == SLB::Contact_kind::convex) {
      REQUIRE(c.normals.size() == 2);
      CHECK((c.point == Point(0, 0) || c.point == Point(4, 0)));
    }
  // ids are 0..n-1 in order
  for(std::size_t i = 0; i < paper.size(); ++i) CHECK(paper[i].id == i);
}

TEST_CASE("contacts: isolated contact points", "[contacts]")
{
  // B touches the convex corner (1,1) of A only
  Pair corner = SLB::read_interlocked_pair_wkt<K>("MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((1 1,2 1,2 2,1 2,1 1)))");
  CHECK(corner.contacts().segments.empty());
  REQUIRE(corner.contacts().points.size() == 1);
  CHECK(corner.contacts().points[0].point == Point(1, 1));
  CHECK(corner.contacts().points[0].vertex == std::optional<std::size_t>(2));
  for(SLB::Vertex_model model : {SLB::Vertex_model::strong, SLB::Vertex_model::paper}) {
    const auto pts = SLB::sample_contact_points(corner, 3, model);
    REQUIRE(pts.size() == 1);
    CHECK(pts[0].kind == SLB::Contact_kind::convex); // no splitting: B is not along the edges
    REQUIRE(pts[0].normals.size() == 2);
    CHECK(pts[0].normals[0] == Vector(1, 0));
    CHECK(pts[0].normals[1] == Vector(0, 1));
  }
  // a vertex of B touching the interior of A's top edge
  Pair tip = SLB::read_interlocked_pair_wkt<K>("MULTIPOLYGON(((0 0,1 0,1 1,0 1,0 0)),((0.5 1,1 2,0 2,0.5 1)))");
  REQUIRE(tip.contacts().points.size() == 1);
  CHECK_FALSE(tip.contacts().points[0].vertex.has_value());
  const auto pts = SLB::sample_contact_points(tip, 3, SLB::Vertex_model::strong);
  REQUIRE(pts.size() == 1);
  CHECK(pts[0].point == Point(q(1, 2), 1));
  CHECK(pts[0].kind == SLB::Contact_kind::edge);
  CHECK(pts[0].normals[0] == Vector(0, 1));
  // a vertex of B in A's notch: the reflex vertex (1,1) of an L-shaped A
  Pair notch = SLB::read_interlocked_pair_wkt<K>(
    "MULTIPOLYGON(((0 0,2 0,2 1,1 1,1 2,0 2,0 0)),((1 1,3 2,2 3,1 1)))");
  REQUIRE(notch.contacts().points.size() == 1);
  const auto np = SLB::sample_contact_points(notch, 3, SLB::Vertex_model::strong);
  REQUIRE(np.size() == 1);
  CHECK(np[0].kind == SLB::Contact_kind::concave);
  // B touching A along an edge and at a separate point: one segment, one isolated point
  Pair both = SLB::read_interlocked_pair_wkt<K>(
    "MULTIPOLYGON(((0 0,4 0,4 1,0 1,0 0)),((4 0,0 0,-0.5 0,-0.5 -1,6 -1,6 3,-1 3,-1 2.5,2 1,5 2.5,5 0,4 0)))");
  CHECK(both.contacts().segments.size() == 1);
  REQUIRE(both.contacts().points.size() == 1);
  CHECK(both.contacts().points[0].point == Point(2, 1));
}

TEST_CASE("contacts: B with holes, and A inside one of them", "[contacts]")
{
  // the ice block has a second, empty hole; only the hole around A is in contact
  Pair p = SLB::read_interlocked_pair_wkt<K>(
    "MULTIPOLYGON(((1 1,3 1,3 2,1 2,1 1)),((0 0,10 0,10 10,0 10,0 0),(1 1,1 2,3 2,3 1,1 1),(5 5,5 7,7 7,7 5,5 5)))");
  CHECK(p.contacts().segments.size() == 4);
  const auto pts = SLB::sample_contact_points(p, 3, SLB::Vertex_model::strong);
  CHECK(pts.size() == 4 * 2 + 4); // 4 convex corners split in two, 4 midpoints
  // A partly in contact with the hole: the hole is larger on one side
  Pair partial = SLB::read_interlocked_pair_wkt<K>(
    "MULTIPOLYGON(((1 1,3 1,3 2,1 2,1 1)),((0 0,10 0,10 10,0 10,0 0),(1 1,1 2,3 2,5 3,5 1,1 1)))");
  // contact: bottom edge, left edge, top edge; not the right edge (the hole extends there)
  CHECK(partial.contacts().segments.size() == 3);
}

TEST_CASE("classification: collinear vertices are edge points", "[contacts]")
{
  Pair p = SLB::read_interlocked_pair_wkt<K>("POLYGON((0 0, 1 0, 2 0, 2 1, 0 1, 0 0))");
  REQUIRE(p.atomic().size() == 5);
  CHECK(p.contacts().segments.size() == 5);
  const auto pts = SLB::sample_contact_points(p, 3, SLB::Vertex_model::paper);
  int at_10 = 0;
  for(const auto& c : pts)
    if(c.point == Point(1, 0)) {
      ++at_10;
      CHECK(c.kind == SLB::Contact_kind::edge);
      CHECK(c.normals.size() == 1);
    }
  CHECK(at_10 == 1);
  CHECK(pts.size() == 5 + 5); // 5 vertices, 5 midpoints
}

TEST_CASE("classification counts on the bundled shapes and the real outlines", "[contacts][shapes]")
{
  // hand counts of the shapes we drew (convex, concave vertices of A)
  struct Expected { const char* file; int vertices, convex, concave; };
  const std::vector<Expected> drawn = {
    {"cavity", 8, 6, 2}, {"spiral", 14, 9, 5}, {"dumbbell", 12, 8, 4}, {"four_notch", 16, 12, 4}};
  for(const Expected& e : drawn) {
    INFO(e.file);
    const Turns t = count_turns(file_text(std::string(DIVSEP_DATA_DIR) + "/" + e.file + ".wkt"));
    CHECK(t.vertices == e.vertices);
    CHECK(t.convex == e.convex);
    CHECK(t.concave == e.concave);
  }
  std::vector<std::string> files;
  for(const auto& entry : std::filesystem::directory_iterator(DIVSEP_DATA_DIR))
    if(entry.path().extension() == ".wkt") files.push_back(entry.path().string());
  for(const auto& entry : std::filesystem::directory_iterator(DIVSEP_DATA_DIR "/real"))
    if(entry.path().extension() == ".wkt") files.push_back(entry.path().string());
  REQUIRE(files.size() >= 5 + 17);
  for(const std::string& f : files) {
    INFO(f);
    Pair p = SLB::read_interlocked_pair_wkt_file<K>(f);
    const Turns t = count_turns(file_text(f));
    const int n = static_cast<int>(p.atomic().size());
    CHECK(n == t.vertices);
    // all of the boundary of A is in contact with the ice (box or explicit block)
    CHECK(static_cast<int>(p.contacts().segments.size()) == n);
    for(int k : {3, 5}) {
      auto strong = kinds(SLB::sample_contact_points(p, static_cast<std::size_t>(k), SLB::Vertex_model::strong));
      CHECK(strong[SLB::Contact_kind::edge] == 2 * t.convex + t.straight + n * (k - 2));
      CHECK(strong[SLB::Contact_kind::convex] == 0);
      CHECK(strong[SLB::Contact_kind::concave] == t.concave);
      auto paper = kinds(SLB::sample_contact_points(p, static_cast<std::size_t>(k), SLB::Vertex_model::paper));
      CHECK(paper[SLB::Contact_kind::edge] == t.straight + n * (k - 2));
      CHECK(paper[SLB::Contact_kind::convex] == t.convex);
      CHECK(paper[SLB::Contact_kind::concave] == t.concave);
    }
  }
}

TEST_CASE("normals: exact outward normals of the counter-clockwise A", "[contacts]")
{
  Pair p = SLB::read_interlocked_pair_wkt<K>("POLYGON((0 0, 3 0, 0 4))");
  CHECK(SLB::outward_normal(p.atomic(), 0) == Vector(0, -3));
  CHECK(SLB::outward_normal(p.atomic(), 1) == Vector(4, 3));
  CHECK(SLB::outward_normal(p.atomic(), 2) == Vector(-4, 0));
  // each normal points away from A: the midpoint plus a small multiple of it is outside
  for(std::size_t i = 0; i < 3; ++i) {
    const K::Segment_2 e = p.atomic().edge(static_cast<int>(i));
    const Point m = CGAL::midpoint(e.source(), e.target());
    CHECK(p.atomic().bounded_side(m + SLB::outward_normal(p.atomic(), i) / FT(100)) == CGAL::ON_UNBOUNDED_SIDE);
  }
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("generate_leaves_2: Theorem 3 shapes are exact and simple", "[generator]")
{
  for(int n = 3; n <= 12; ++n) {
    INFO("n = " << n);
    const CGAL::Polygon_2<K> a = SLB::generate_leaves_2<K>(n);
    CHECK(a.is_simple());
    CHECK(a.size() == static_cast<std::size_t>(6 * n));
    Pair p(a);
    const auto pts = SLB::sample_contact_points(p, 3, SLB::Vertex_model::strong);
    int tips = 0;
    for(const auto& c : pts)
      if(c.kind == SLB::Contact_kind::concave) {
        ++tips;
        // the tip lies exactly on the unit circle
        CHECK(c.point.x() * c.point.x() + c.point.y() * c.point.y() == FT(1));
        // the notch opening: the angle between the two edges at the tip is 180/n degrees
        const double cosine = CGAL::to_double((c.normals[0] * c.normals[1])) /
                              std::sqrt(CGAL::to_double(c.normals[0].squared_length() * c.normals[1].squared_length()));
        CHECK(std::acos(-cosine) * 180 / 3.14159265358979 == Approx(180.0 / n).margin(1e-3));
      }
    CHECK(tips == n);
    // every coordinate has a finite decimal expansion, and the WKT reads back exactly
    for(const Point& v : a.vertices()) {
      CHECK(SLB::to_decimal_string(v.x()).has_value());
      CHECK(SLB::to_decimal_string(v.y()).has_value());
    }
    std::ostringstream os;
    SLB::write_polygon_wkt(os, a);
    CHECK(os.str().find('/') == std::string::npos);
    CHECK(SLB::read_interlocked_pair_wkt<K>(os.str()).atomic() == a);
  }
  SLB::Leaves_options narrow;
  narrow.opening_degrees = 5;
  CHECK(SLB::generate_leaves_2<K>(30, narrow).is_simple());
  CHECK(SLB::generate_leaves_2<K>(200).is_simple());
  CHECK_THAT(error_of([] { SLB::generate_leaves_2<K>(1); }), Catch::Contains("between 2 and 1000"));
  SLB::Leaves_options wide;
  wide.opening_degrees = 72;
  CHECK_THAT(error_of([&] { SLB::generate_leaves_2<K>(5, wide); }), Catch::Contains("(0, 360/N)"));
  wide.opening_degrees = -1;
  CHECK_THAT(error_of([&] { SLB::generate_leaves_2<K>(5, wide); }), Catch::Contains("(0, 360/N)"));
}

TEST_CASE("JSON: exact rationals as strings", "[json]")
{
  namespace J = SLB::JSON;
  CHECK(J::number(q(-3, 7)) == "\"-3/7\"");
  CHECK(J::pair(Point(q(1, 10), 2)) == "[\"1/10\",\"2\"]");
  CHECK(J::quote("a\"b\\c\n") == "\"a\\\"b\\\\c\\n\"");
  SLB::Contact_point_2<K> c{4, Point(1, 2), SLB::Contact_kind::concave, {Vector(1, 0), Vector(0, -1)}, 0, std::nullopt};
  CHECK(J::contact(c) == "{\"id\":4,\"point\":[\"1\",\"2\"],\"kind\":\"concave\",\"normals\":[[\"1\",\"0\"],[\"0\",\"-1\"]]}");
}
