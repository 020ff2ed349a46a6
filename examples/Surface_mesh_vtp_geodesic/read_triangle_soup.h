// Reading a triangle soup from OFF, OBJ, PLY or STL bytes, for the
// command-line programs and the fuzz targets.  Every number is checked: a
// vertex index must be a plain non-negative integer within range (no sign,
// no fraction, no overflow), a coordinate a finite number, a count no larger
// than the file can hold, and anything not understood is refused.  A
// refusal throws std::invalid_argument with a one-line message.
//
// The file's vertices are the soup's points in file order (STL, which has
// no shared vertices, numbers its distinct points in order of appearance);
// the faces are the file's faces, in file order, with their vertex order.

#ifndef SMVG_EXAMPLE_READ_TRIANGLE_SOUP_H
#define SMVG_EXAMPLE_READ_TRIANGLE_SOUP_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh_vtp_geodesic/triangle_soup_to_surface_mesh.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace Smvg_example {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;

struct Triangle_soup
{
  std::vector<Kernel::Point_3> points;
  std::vector<std::array<std::size_t, 3> > triangles;
};

enum class Mesh_format { off, obj, ply, stl };

namespace soup_io {

[[noreturn]] inline void refuse(const std::string& message) { throw std::invalid_argument(message); }

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// A token of the file in a message: at most 40 bytes, control bytes escaped
// (a NUL would end the message's C string, a newline split it).
inline std::string quoted(std::string_view token)
{
  const std::size_t shown = 40;   // a hostile token may be long
  std::string r = "'";
  for(char c : token.substr(0, shown)) {
    const unsigned char u = static_cast<unsigned char>(c);
    if(u < 0x20 || u == 0x7f) {
      const char* hex = "0123456789abcdef";
      r += "\\x";
      r += hex[u >> 4];
      r += hex[u & 15];
    } else {
      r += c;
    }
  }
  return r + (token.size() > shown ? "...'" : "'");
}

// A plain non-negative decimal integer; `value` saturates at SIZE_MAX (see count_text).
inline bool parse_unsigned(std::string_view token, std::size_t& value)
{
  if(token.empty()) return false;
  value = 0;
  for(char c : token) {
    if(c < '0' || c > '9') return false;
    const std::size_t digit = static_cast<std::size_t>(c - '0');
    value = value > (SIZE_MAX - digit) / 10 ? SIZE_MAX : 10 * value + digit;
  }
  return true;
}

// A count read by parse_unsigned, as a message shows it.
inline std::string count_text(std::size_t count)
{
  return count == SIZE_MAX ? std::to_string(count) + " or more" : std::to_string(count);
}

// A finite decimal number, as C's strtod reads it in the "C" locale (a
// leading '+', an exponent; an underflow is the nearest representable
// value).  Not hexadecimal: no mesh format has it, nor CGAL's readers.
inline bool parse_finite(std::string_view token, double& value)
{
  if(token.empty() || is_space(token[0]) || token.find_first_of("xX") != std::string_view::npos) return false;
  const std::string copy(token);   // strtod needs the terminating NUL
  char* end = nullptr;
  value = std::strtod(copy.c_str(), &end);
  return end == copy.c_str() + copy.size() && std::isfinite(value);
}

inline std::string in_line(std::size_t line) { return " (line " + std::to_string(line) + ")"; }

inline Kernel::Point_3 point_from(std::string_view x, std::string_view y, std::string_view z, const std::string& where)
{
  double c[3];
  const std::string_view t[3] = { x, y, z };
  for(int i = 0; i < 3; ++i)
    if(!parse_finite(t[i], c[i])) refuse(where + ": " + quoted(t[i]) + " is not a finite number");
  return Kernel::Point_3(c[0], c[1], c[2]);
}

// The lines of a text, each split into whitespace-separated tokens with the
// comment from `comment` to the end of the line removed; blank lines are skipped.
class Text_lines
{
public:
  Text_lines(std::string_view text, char comment) : m_text(text), m_comment(comment) {}

  bool next()
  {
    while(m_at < m_text.size()) {
      const std::size_t end = (std::min)(m_text.find('\n', m_at), m_text.size());
      std::string_view line = m_text.substr(m_at, end - m_at);
      m_at = end + 1;
      ++m_line;
      const std::size_t hash = line.find(m_comment);
      if(hash != std::string_view::npos) line = line.substr(0, hash);
      m_tokens.clear();
      for(std::size_t i = 0; i < line.size();) {
        while(i < line.size() && is_space(line[i])) ++i;
        const std::size_t b = i;
        while(i < line.size() && !is_space(line[i])) ++i;
        if(i > b) m_tokens.push_back(line.substr(b, i - b));
      }
      if(!m_tokens.empty()) return true;
    }
    return false;
  }
  const std::vector<std::string_view>& tokens() const { return m_tokens; }
  std::size_t line() const { return m_line; }

private:
  std::string_view m_text;
  char m_comment;
  std::size_t m_at = 0, m_line = 0;
  std::vector<std::string_view> m_tokens;
};

// A vertex index of face `face` given as `token` in a format that numbers from 0.
inline std::size_t index_from(std::string_view token, std::size_t face, std::size_t vertices, const std::string& where)
{
  std::size_t i;
  if(!parse_unsigned(token, i))
    refuse("face " + std::to_string(face) + where + ": " + quoted(token) + " is not a vertex index (a non-negative integer)");
  if(i >= vertices)
    refuse("face " + std::to_string(face) + where + ": vertex index " + std::string(token.substr(0, 40)) +
           " is out of range (the mesh has " + std::to_string(vertices) + " vertices)");
  return i;
}

inline void check_counts_fit(std::size_t vertices, std::size_t vertex_bytes, std::size_t faces, std::size_t face_bytes,
                             std::size_t file_bytes, const char* what)
{
  // One byte of slack: the last line may lack its newline.
  const std::size_t room = file_bytes + 1;
  if(vertices > room / vertex_bytes || faces > room / face_bytes ||
     vertices * vertex_bytes > room - faces * face_bytes)
    refuse(std::string("the ") + what + " claims " + count_text(vertices) + " vertices and " + count_text(faces) +
           " faces, more than a file of " + std::to_string(file_bytes) + " bytes can hold");
}

// ---------------------------------------------------------------------------
// OFF (ASCII; the C, N and ST variants, whose extra vertex values are skipped)

inline void read_off(std::string_view text, Triangle_soup& soup)
{
  Text_lines lines(text, '#');
  if(!lines.next()) refuse("not an OFF file (it is empty)");
  std::string_view keyword = lines.tokens()[0];
  const bool is_off = keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF";
  std::string_view prefix = is_off ? keyword.substr(0, keyword.size() - 3) : std::string_view();
  if(prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
  if(!prefix.empty() && prefix[0] == 'C') prefix.remove_prefix(1);
  if(!prefix.empty() && prefix[0] == 'N') prefix.remove_prefix(1);
  if(!is_off) refuse("not an OFF file (it starts with " + quoted(keyword) + ", not OFF)");
  if(prefix == "4" || prefix == "n" || prefix == "4n") refuse("4D and nD OFF files are not supported (header " + quoted(keyword) + ")");
  if(!prefix.empty()) refuse("unknown OFF variant " + quoted(keyword));
  std::vector<std::string_view> counts(lines.tokens().begin() + 1, lines.tokens().end());
  if(!counts.empty() && counts[0] == "BINARY") refuse("binary OFF files are not supported");
  if(counts.empty()) {
    if(!lines.next()) refuse("the OFF file ends before its counts of vertices and faces");
    counts = lines.tokens();
  }
  std::size_t nv, nf, ne;
  if(counts.size() < 2 || counts.size() > 3 || !parse_unsigned(counts[0], nv) || !parse_unsigned(counts[1], nf) ||
     (counts.size() == 3 && !parse_unsigned(counts[2], ne)))
    refuse("the OFF counts" + in_line(lines.line()) + " must be 2 or 3 non-negative integers: vertices, faces, edges" +
           (counts.size() > 3 ? " (then one vertex, then one face, per line)" : ""));
  check_counts_fit(nv, 6, nf, 8, text.size(), "OFF header");   // "0 0 0\n", "3 0 1 2\n"
  soup.points.reserve(nv);
  soup.triangles.reserve(nf);

  for(std::size_t v = 0; v < nv; ++v) {
    if(!lines.next())
      refuse("the OFF file ends after " + std::to_string(v) + " of its " + std::to_string(nv) + " vertices (one per line)");
    const auto& t = lines.tokens();
    const std::string where = "vertex " + std::to_string(v) + in_line(lines.line());
    if(t.size() < 3) refuse(where + " has " + std::to_string(t.size()) + " coordinates, not 3");
    soup.points.push_back(point_from(t[0], t[1], t[2], where));
  }
  for(std::size_t f = 0; f < nf; ++f) {
    if(!lines.next())
      refuse("the OFF file ends after " + std::to_string(f) + " of its " + std::to_string(nf) + " faces (one per line)");
    const auto& t = lines.tokens();
    const std::string where = in_line(lines.line());
    std::size_t n;
    if(!parse_unsigned(t[0], n))
      refuse("face " + std::to_string(f) + where + ": " + quoted(t[0]) + " is not a number of vertices");
    if(n != 3) refuse(CGAL::Surface_mesh_vtp_geodesics_3::internal::non_triangle_face_message(f, n, where));
    if(t.size() < 4) refuse("face " + std::to_string(f) + where + " lists " + std::to_string(t.size() - 1) + " of its 3 vertices");
    std::array<std::size_t, 3> triangle;
    for(int k = 0; k < 3; ++k) triangle[k] = index_from(t[1 + k], f, nv, where);
    soup.triangles.push_back(triangle);   // values after the indices are a colour
  }
  if(lines.next()) refuse("unexpected content after the last face" + in_line(lines.line()));
}

// ---------------------------------------------------------------------------
// OBJ (v and f; indices from 1, negative ones relative; vt, vn, groups,
// materials and other known statements are skipped)

inline void read_obj(std::string_view text, Triangle_soup& soup)
{
  static const char* const skipped[] = {
    "vt", "vn", "vp", "g", "o", "s", "mg", "usemtl", "mtllib", "l", "p", "bevel", "lod", "ctech", "c_interp",
    "usemap", "stech", "d_interp", "shadow_obj", "trace_obj", "cstype", "deg", "step", "bmat", "con", "curv",
    "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "bsp", "bzp", "cdc", "cdp", "res" };
  Text_lines lines(text, '#');
  struct Forward { std::size_t face, line; std::string token; };
  std::vector<Forward> later;   // positive indices may refer to vertices given later
  while(lines.next()) {
    const auto& t = lines.tokens();
    const std::string where = in_line(lines.line());
    if(t[0] == "v") {
      const std::string vertex = "vertex " + std::to_string(soup.points.size() + 1) + where;
      // x y z, then w or an r g b colour (read, not used): nothing else.
      if(t.size() != 4 && t.size() != 5 && t.size() != 7)
        refuse(vertex + " has " + std::to_string(t.size() - 1) + " numbers, not 3 (x y z), 4 (and w) or 6 (and a colour)");
      for(std::size_t k = 4; k < t.size(); ++k) {
        double ignored;
        if(!parse_finite(t[k], ignored)) refuse(vertex + ": " + quoted(t[k]) + " is not a finite number");
      }
      soup.points.push_back(point_from(t[1], t[2], t[3], vertex));
    } else if(t[0] == "f") {
      const std::size_t f = soup.triangles.size();
      if(t.size() != 4) refuse(CGAL::Surface_mesh_vtp_geodesics_3::internal::non_triangle_face_message(f, t.size() - 1, where));
      std::array<std::size_t, 3> triangle;
      for(int k = 0; k < 3; ++k) {
        // v, v/vt, v/vt/vn or v//vn: only v is read; the others must be integers or empty.
        const std::string_view ref = t[1 + k];
        const std::string_view v = ref.substr(0, ref.find('/'));
        for(std::size_t at = ref.find('/'); at != std::string_view::npos;) {
          const std::size_t end = ref.find('/', at + 1);
          std::string_view part = ref.substr(at + 1, end == std::string_view::npos ? end : end - at - 1);
          if(!part.empty() && part[0] == '-') part.remove_prefix(1);
          std::size_t ignored;
          if(!part.empty() && !parse_unsigned(part, ignored))
            refuse("face " + std::to_string(f) + where + ": " + quoted(ref) + " is not a vertex reference");
          at = end;
        }
        const bool relative = !v.empty() && v[0] == '-';
        std::size_t i;
        if(!parse_unsigned(relative ? v.substr(1) : v, i) || i == 0)
          refuse("face " + std::to_string(f) + where + ": " + quoted(ref) +
                 " is not a vertex index (a non-zero integer, from 1 or relative from -1)");
        if(relative) {
          if(i > soup.points.size())
            refuse("face " + std::to_string(f) + where + ": relative vertex index " + std::string(v.substr(0, 40)) +
                   " is out of range (" + std::to_string(soup.points.size()) + " vertices precede it)");
          triangle[k] = soup.points.size() - i;
        } else {
          triangle[k] = i - 1;
          if(i > soup.points.size()) later.push_back(Forward{f, lines.line(), std::string(v.substr(0, 40))});
        }
      }
      soup.triangles.push_back(triangle);
    } else if(std::find(std::begin(skipped), std::end(skipped), t[0]) == std::end(skipped)) {
      refuse("unknown OBJ statement " + quoted(t[0]) + where);
    }
  }
  for(const Forward& x : later) {
    std::size_t i;
    parse_unsigned(x.token, i);
    if(i > soup.points.size())
      refuse("face " + std::to_string(x.face) + in_line(x.line) + ": vertex index " + x.token +
             " is out of range (the file has " + std::to_string(soup.points.size()) + " vertices)");
  }
}

// ---------------------------------------------------------------------------
// STL (ASCII or binary; equal points are one vertex)

class Point_numbering
{
public:
  std::size_t number(Triangle_soup& soup, const std::array<double, 3>& p)
  {
    // -0 and 0 are one point (std::map's < makes them equal); NaN was refused before.
    const auto it = m_number.emplace(p, soup.points.size());
    if(it.second) soup.points.push_back(Kernel::Point_3(p[0], p[1], p[2]));
    return it.first->second;
  }

private:
  std::map<std::array<double, 3>, std::size_t> m_number;
};

inline std::uint32_t little_endian_u32(const unsigned char* b)
{
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

inline float little_endian_float(const unsigned char* b)
{
  const std::uint32_t u = little_endian_u32(b);
  float x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

inline void read_binary_stl(std::string_view bytes, Triangle_soup& soup)
{
  const unsigned char* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = little_endian_u32(b + 80);
  Point_numbering numbering;
  for(std::size_t f = 0; f < n; ++f) {
    const unsigned char* t = b + 84 + 50 * f + 12;   // after the normal
    std::array<std::size_t, 3> triangle;
    for(int k = 0; k < 3; ++k) {
      std::array<double, 3> p;
      for(int i = 0; i < 3; ++i) {
        p[i] = little_endian_float(t + 12 * k + 4 * i);
        if(!std::isfinite(p[i]))
          refuse("triangle " + std::to_string(f) + " has a coordinate that is not a finite number");
      }
      triangle[k] = numbering.number(soup, p);
    }
    soup.triangles.push_back(triangle);
  }
}

inline void read_ascii_stl(std::string_view text, Triangle_soup& soup)
{
  // Keywords are whitespace-separated tokens; "solid" and "endsolid" take the rest of their line as a name.
  Text_lines lines(text, '\0');
  Point_numbering numbering;
  std::vector<std::string_view> tokens;
  std::vector<std::size_t> token_line;
  bool in_solid = false;
  while(lines.next()) {
    const auto& t = lines.tokens();
    if(t[0] == "solid" || t[0] == "endsolid") {
      if((t[0] == "solid") == in_solid) refuse("ASCII STL: unexpected " + quoted(t[0]) + in_line(lines.line()));
      in_solid = !in_solid;
      tokens.push_back(t[0]);
      token_line.push_back(lines.line());
      continue;
    }
    for(std::string_view s : t) { tokens.push_back(s); token_line.push_back(lines.line()); }
  }
  if(in_solid) refuse("ASCII STL: the file ends inside a solid (no endsolid)");
  std::size_t at = 0;
  auto expect = [&](const char* keyword) {
    if(at >= tokens.size()) refuse(std::string("ASCII STL: the file ends where '") + keyword + "' is expected");
    if(tokens[at] != keyword)
      refuse(std::string("ASCII STL: '") + keyword + "' expected, not " + quoted(tokens[at]) + in_line(token_line[at]));
    ++at;
  };
  while(at < tokens.size()) {
    expect("solid");
    while(at < tokens.size() && tokens[at] == "facet") {
      ++at;
      expect("normal");
      if(tokens.size() - at < 3) refuse("ASCII STL: the file ends inside a facet normal");
      at += 3;   // the normal is not used (writers put NaN there for degenerate facets)
      expect("outer");
      expect("loop");
      std::array<std::size_t, 3> triangle;
      for(int k = 0; k < 3; ++k) {
        expect("vertex");
        if(tokens.size() - at < 3) refuse("ASCII STL: the file ends inside a vertex");
        const Kernel::Point_3 p = point_from(tokens[at], tokens[at + 1], tokens[at + 2],
                                             "triangle " + std::to_string(soup.triangles.size()) + in_line(token_line[at]));
        at += 3;
        triangle[k] = numbering.number(soup, {{p.x(), p.y(), p.z()}});
      }
      if(at < tokens.size() && tokens[at] == "vertex")
        refuse(CGAL::Surface_mesh_vtp_geodesics_3::internal::non_triangle_face_message(soup.triangles.size(), 4, in_line(token_line[at])));
      expect("endloop");
      expect("endfacet");
      soup.triangles.push_back(triangle);
    }
    expect("endsolid");
  }
}

inline void read_stl(std::string_view bytes, Triangle_soup& soup)
{
  // Binary: an 80-byte header (which may start with "solid" too), a count, 50 bytes per triangle.
  if(bytes.size() >= 84) {
    const std::size_t n = little_endian_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
    if(84 + 50 * n == bytes.size()) { read_binary_stl(bytes, soup); return; }
  }
  // ASCII: text starting with "solid" (a binary file has NUL bytes, in its floats at least).
  std::size_t first = 0;
  while(first < bytes.size() && is_space(bytes[first])) ++first;
  if(bytes.substr(first, 5) == "solid" && bytes.find('\0') == std::string_view::npos) { read_ascii_stl(bytes, soup); return; }
  if(bytes.size() < 84) refuse("not an STL file (too short for a binary STL, and no ASCII STL text starting with 'solid')");
  const std::size_t n = little_endian_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
  refuse("not an STL file: as a binary STL of " + std::to_string(n) + " triangles it would have " +
         std::to_string(84 + 50 * n) + " bytes, it has " + std::to_string(bytes.size()) +
         " (and it is no ASCII STL text starting with 'solid')");
}

// ---------------------------------------------------------------------------
// PLY (ASCII and binary; vertex x, y, z and face vertex_indices or
// vertex_index are read, other properties and elements skipped)

struct Ply_property
{
  std::string name;
  int type = 0;         // scalar type, or the list's item type
  int count_type = 0;   // 0 for a scalar
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

// Types are numbered by their size in bytes, negative for signed integers,
// 4 + 100 for float and 8 + 100 for double.
inline int ply_type(std::string_view t)
{
  if(t == "char" || t == "int8") return -1;
  if(t == "uchar" || t == "uint8") return 1;
  if(t == "short" || t == "int16") return -2;
  if(t == "ushort" || t == "uint16") return 2;
  if(t == "int" || t == "int32") return -4;
  if(t == "uint" || t == "uint32") return 4;
  if(t == "float" || t == "float32") return 104;
  if(t == "double" || t == "float64") return 108;
  return 0;
}
inline std::size_t ply_size(int type) { return static_cast<std::size_t>(std::abs(type) % 100); }
inline bool ply_is_integer(int type) { return std::abs(type) < 100; }

// Reads the scalars of the body, as text tokens or as binary values.
class Ply_body
{
public:
  Ply_body(std::string_view body, int format) : m_body(body), m_format(format) {}

  // The next value of `type` as a double (integers up to 2^53 are exact).
  // In ASCII, a value that is read must be a number of the type (`noun`
  // names it in the message); a skipped one (`noun` null) need only be there.
  double value(int type, const std::string& what, const char* noun)
  {
    if(m_format == 0) {
      while(m_at < m_body.size() && is_space(m_body[m_at])) ++m_at;
      const std::size_t b = m_at;
      while(m_at < m_body.size() && !is_space(m_body[m_at])) ++m_at;
      const std::string_view token = m_body.substr(b, m_at - b);
      if(token.empty()) refuse("the PLY file ends inside " + what);
      if(!noun) return 0;
      double x;
      if(ply_is_integer(type)) {
        const bool negative = token[0] == '-';
        std::size_t u;
        if(!parse_unsigned(negative ? token.substr(1) : token, u) || (negative && type > 0))
          refuse(what + ": " + quoted(token) + " is not " + noun);
        // Within the declared type: 2^(8 size - 1) for a signed one, 2^(8 size) - 1 for an unsigned one.
        const std::size_t bits = 8 * ply_size(type);
        const std::size_t limit = type < 0 ? std::size_t(1) << (bits - 1) : (std::size_t(1) << (bits - 1) << 1) - 1;
        if(u > limit || (type < 0 && !negative && u == limit))
          refuse(what + ": " + quoted(token) + " is out of the range of the property's type");
        x = negative ? -static_cast<double>(u) : static_cast<double>(u);
      } else if(!parse_finite(token, x)) {
        refuse(what + ": " + quoted(token) + " is not " + noun);
      }
      // A float property holds a float, as in binary (beyond its range: infinite, refused by the caller).
      return type == 104 ? static_cast<double>(static_cast<float>(x)) : x;
    }
    const std::size_t n = ply_size(type);
    if(m_body.size() - m_at < n) refuse("the PLY file ends inside " + what);
    unsigned char b[8];
    for(std::size_t i = 0; i < n; ++i)
      b[i] = static_cast<unsigned char>(m_body[m_at + (m_format == 1 ? i : n - 1 - i)]);   // to little endian
    m_at += n;
    std::uint64_t u = 0;
    for(std::size_t i = n; i-- > 0;) u = u << 8 | b[i];
    switch(type) {
      case -1: return static_cast<std::int8_t>(u);
      case -2: return static_cast<std::int16_t>(u);
      case -4: return static_cast<std::int32_t>(u);
      case 104: { std::uint32_t w = static_cast<std::uint32_t>(u); float f; std::memcpy(&f, &w, 4); return f; }
      case 108: { double d; std::memcpy(&d, &u, 8); return d; }
      default: return static_cast<double>(u);
    }
  }

  // The bytes left, which a list of `count` items of `type` must not exceed.
  bool can_hold(std::size_t count, int type) const
  {
    const std::size_t left = m_body.size() - m_at;
    return m_format == 0 ? count <= left / 2 + 1 : count <= left / ply_size(type);
  }

  bool at_end()
  {
    if(m_format == 0)
      while(m_at < m_body.size() && is_space(m_body[m_at])) ++m_at;
    return m_at == m_body.size();
  }

private:
  std::string_view m_body;
  int m_format;   // 0 ASCII, 1 little endian, 2 big endian
  std::size_t m_at = 0;
};

inline void read_ply(std::string_view bytes, Triangle_soup& soup)
{
  // The header: text lines up to "end_header".
  std::vector<Ply_element> elements;
  int format = -1;
  std::size_t at = 0, line = 0;
  for(;;) {
    const std::size_t end = bytes.find('\n', at);
    if(end == std::string_view::npos) refuse("the PLY header has no end_header line");
    std::string_view text = bytes.substr(at, end - at);
    at = end + 1;
    ++line;
    if(!text.empty() && text.back() == '\r') text.remove_suffix(1);
    std::vector<std::string_view> t;
    for(std::size_t i = 0; i < text.size();) {
      while(i < text.size() && is_space(text[i])) ++i;
      const std::size_t b = i;
      while(i < text.size() && !is_space(text[i])) ++i;
      if(i > b) t.push_back(text.substr(b, i - b));
    }
    if(line == 1) {
      if(t.size() != 1 || t[0] != "ply") refuse("not a PLY file (the first line is not 'ply')");
      continue;
    }
    if(t.empty()) continue;
    if(t[0] == "comment" || t[0] == "obj_info") continue;
    if(t[0] == "end_header") break;
    if(t[0] == "format") {
      if(t.size() != 3 || t[2] != "1.0") refuse("unknown PLY format line" + in_line(line));
      format = t[1] == "ascii" ? 0 : t[1] == "binary_little_endian" ? 1 : t[1] == "binary_big_endian" ? 2 : -1;
      if(format < 0) refuse("unknown PLY format " + quoted(t[1]));
    } else if(t[0] == "element") {
      Ply_element e;
      if(t.size() != 3 || !parse_unsigned(t[2], e.count))
        refuse("a PLY element line must be 'element NAME COUNT'" + in_line(line));
      e.name = std::string(t[1]);
      if(e.name == "tristrips") refuse("PLY triangle strips (element tristrips) are not supported");
      elements.push_back(e);
    } else if(t[0] == "property") {
      if(elements.empty()) refuse("a PLY property before any element" + in_line(line));
      Ply_property p;
      const bool list = t.size() == 5 && t[1] == "list";
      if(!list && t.size() != 3) refuse("a PLY property line must be 'property TYPE NAME' or 'property list TYPE TYPE NAME'" + in_line(line));
      p.count_type = list ? ply_type(t[2]) : 0;
      p.type = ply_type(t[list ? 3 : 1]);
      p.name = std::string(t.back());
      if(p.type == 0 || (list && p.count_type == 0)) refuse("unknown PLY type" + in_line(line));
      if(list && !ply_is_integer(p.count_type)) refuse("a PLY list count must have an integer type" + in_line(line));
      elements.back().properties.push_back(p);
    } else {
      refuse("unknown PLY header line " + quoted(t[0]) + in_line(line));
    }
  }
  if(format < 0) refuse("the PLY header has no format line");
  const std::string_view body = bytes.substr(at);

  // Which properties are read, and whether the counts fit in the file.
  const Ply_element* vertex = nullptr;
  const Ply_element* face = nullptr;
  std::size_t needed = 0;
  for(const Ply_element& e : elements) {
    if(e.name == "vertex") {
      if(vertex) refuse("the PLY file has two vertex elements");
      vertex = &e;
      for(const char* c : { "x", "y", "z" }) {
        const auto p = std::find_if(e.properties.begin(), e.properties.end(), [&](const Ply_property& q) { return q.name == c; });
        if(p == e.properties.end() || p->count_type != 0) refuse(std::string("the PLY vertices have no scalar property ") + c);
      }
    } else if(e.name == "face") {
      if(face) refuse("the PLY file has two face elements");
      face = &e;
      const auto p = std::find_if(e.properties.begin(), e.properties.end(), [](const Ply_property& q) {
        return q.name == "vertex_indices" || q.name == "vertex_index"; });
      if(p == e.properties.end() || p->count_type == 0) refuse("the PLY faces have no list property vertex_indices");
      if(!ply_is_integer(p->type)) refuse("the PLY face property " + p->name + " must have an integer type");
    }
    std::size_t element_bytes = 0;   // at least: "0 " per value in ASCII, the list counts alone
    for(const Ply_property& p : e.properties) element_bytes += format == 0 ? 2 : ply_size(p.count_type ? p.count_type : p.type);
    if(element_bytes == 0) continue;
    if(e.count > (body.size() + 1) / element_bytes || needed + e.count * element_bytes > body.size() + 1)
      refuse("the PLY header claims " + soup_io::count_text(e.count) + " " + soup_io::quoted(e.name) +
             " elements, more than a file of " + std::to_string(bytes.size()) + " bytes can hold");
    needed += e.count * element_bytes;
  }
  if(!vertex) refuse("the PLY file has no vertex element");

  Ply_body data(body, format);
  for(const Ply_element& e : elements) {
    if(e.properties.empty()) continue;   // nothing to read, however many
    const bool is_vertex = &e == vertex, is_face = &e == face;
    for(std::size_t i = 0; i < e.count; ++i) {
      const std::string what = (is_vertex || is_face ? e.name : "element " + soup_io::quoted(e.name)) + " " + std::to_string(i);
      double xyz[3] = { 0, 0, 0 };
      std::array<std::size_t, 3> triangle = {{ 0, 0, 0 }};
      bool has_triangle = false;
      for(const Ply_property& p : e.properties) {
        if(p.count_type == 0) {
          const bool coordinate = is_vertex && (p.name == "x" || p.name == "y" || p.name == "z");
          const double x = data.value(p.type, what, coordinate ? "a finite number" : nullptr);
          if(coordinate) {
            if(!std::isfinite(x)) refuse(what + ": its " + p.name + " is not a finite number");
            xyz[p.name[0] - 'x'] = x;
          }
          continue;
        }
        const double count = data.value(p.count_type, what, "a list length (a non-negative integer)");
        if(count < 0) refuse(what + ": a list has a negative length");
        const bool indices = is_face && !has_triangle && (p.name == "vertex_indices" || p.name == "vertex_index");
        if(indices && count != 3)
          refuse(CGAL::Surface_mesh_vtp_geodesics_3::internal::non_triangle_face_message(i, static_cast<std::size_t>(count)));
        if(!data.can_hold(static_cast<std::size_t>(count), p.type))
          refuse(what + ": a list of " + std::to_string(static_cast<std::size_t>(count)) + " values runs past the end of the file");
        for(std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
          const double x = data.value(p.type, what, indices ? "a vertex index (a non-negative integer)" : nullptr);
          if(!indices) continue;
          if(x < 0) refuse(what + ": vertex index " + std::to_string(static_cast<long long>(x)) + " is negative");
          triangle[k] = static_cast<std::size_t>(x);
        }
        has_triangle = has_triangle || indices;
      }
      if(is_vertex) soup.points.push_back(Kernel::Point_3(xyz[0], xyz[1], xyz[2]));
      if(is_face) soup.triangles.push_back(triangle);
    }
  }
  if(!data.at_end()) refuse("the PLY file has data after its last element (the header's counts do not match it)");
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    for(std::size_t i : soup.triangles[f])
      if(i >= soup.points.size())
        refuse("face " + std::to_string(f) + ": vertex index " + std::to_string(i) + " is out of range (the mesh has " +
               std::to_string(soup.points.size()) + " vertices)");
}

} // namespace soup_io

// The format named by the file's extension, or false.
inline bool mesh_format_of(const std::string& path, Mesh_format& format)
{
  const std::size_t dot = path.find_last_of("./");
  if(dot == std::string::npos || path[dot] != '.') return false;
  std::string ext = path.substr(dot + 1);
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if(ext == "off") format = Mesh_format::off;
  else if(ext == "obj") format = Mesh_format::obj;
  else if(ext == "ply") format = Mesh_format::ply;
  else if(ext == "stl") format = Mesh_format::stl;
  else return false;
  return true;
}

// Parses `bytes` in `format`; throws std::invalid_argument with a one-line message.
inline void read_triangle_soup(std::string_view bytes, Mesh_format format, Triangle_soup& soup)
{
  soup = Triangle_soup();
  switch(format) {
    case Mesh_format::off: soup_io::read_off(bytes, soup); break;
    case Mesh_format::obj: soup_io::read_obj(bytes, soup); break;
    case Mesh_format::ply: soup_io::read_ply(bytes, soup); break;
    case Mesh_format::stl: soup_io::read_stl(bytes, soup); break;
  }
  if(soup.points.empty()) soup_io::refuse("the file has no vertices");
}

// The bytes of the file at `path`; throws std::invalid_argument.
inline std::string read_file_bytes(const std::string& path)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if(fd < 0) soup_io::refuse("cannot open it: " + std::string(std::strerror(errno)));
  struct stat st;
  if(::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    ::close(fd);
    soup_io::refuse("cannot read it: it is a directory");
  }
  std::string bytes;
  if(S_ISREG(st.st_mode)) bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for(;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if(n == 0) break;
    if(n < 0) {
      if(errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      soup_io::refuse("cannot read it: " + std::string(std::strerror(e)));
    }
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return bytes;
}

} // namespace Smvg_example

#endif // SMVG_EXAMPLE_READ_TRIANGLE_SOUP_H
