// compare_distances A B TOLERANCE: the command-line tests' comparison of two
// distance files (one distance per line, "inf" where unreachable): the same
// number of lines, "inf" at the same lines, and every other pair within
// TOLERANCE x the largest finite distance of A (0: bit for bit).  Exit 0 if
// they agree, else 1 with the worst line on standard error.
// A file named FILE.npy:ROW is row ROW of the NumPy float64 matrix FILE.npy
// (--batch-output), its header checked: format 1.0, '<f8', C order, two
// dimensions, and exactly the data the shape says.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <iostream>
#include <string>
#include <vector>

static bool read_npy_row(const std::string& path, std::size_t row, std::vector<double>& d)
{
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto bad = [&](const std::string& why) { std::cerr << "compare_distances: " << path << ": " << why << "\n"; return false; };
  if(!in && !in.eof()) return bad("cannot read it");
  if(bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0 || bytes[6] != 1 || bytes[7] != 0) return bad("not a .npy 1.0 file");
  const std::size_t header_length = static_cast<unsigned char>(bytes[8]) + 256 * static_cast<unsigned char>(bytes[9]);
  if((10 + header_length) % 64 != 0 || bytes.size() < 10 + header_length) return bad("the header is not padded to 64 bytes");
  const std::string header = bytes.substr(10, header_length);
  const std::string prefix = "{'descr': '<f8', 'fortran_order': False, 'shape': (";
  if(header.compare(0, prefix.size(), prefix) != 0 || header.back() != '\n') return bad("unexpected header: " + header);
  std::size_t rows = 0, columns = 0;
  if(std::sscanf(header.c_str() + prefix.size(), "%zu, %zu), }", &rows, &columns) != 2) return bad("no 2D shape: " + header);
  if(bytes.size() != 10 + header_length + 8 * rows * columns) return bad("the data is not rows x columns float64");
  if(row >= rows) return bad("no row " + std::to_string(row));
  for(std::size_t j = 0; j < columns; ++j) {
    std::uint64_t bits = 0;
    for(int b = 0; b < 8; ++b)
      bits |= std::uint64_t(static_cast<unsigned char>(bytes[10 + header_length + 8 * (row * columns + j) + b])) << (8 * b);
    double x;
    std::memcpy(&x, &bits, 8);
    if(std::isnan(x) || x == -INFINITY) return bad("a NaN or -inf");
    d.push_back(x);
  }
  return true;
}

static bool read_distances(const char* path, std::vector<double>& d)
{
  const std::string name = path;
  const std::size_t npy = name.rfind(".npy:");
  if(npy != std::string::npos) return read_npy_row(name.substr(0, npy + 4), std::stoul(name.substr(npy + 5)), d);
  std::ifstream in(path);
  if(!in) { std::cerr << "compare_distances: cannot open " << path << "\n"; return false; }
  for(std::string line; std::getline(in, line);) {
    if(line == "inf") { d.push_back(INFINITY); continue; }
    char* end = nullptr;
    const double x = std::strtod(line.c_str(), &end);
    if(line.empty() || *end != '\0' || !std::isfinite(x)) {
      std::cerr << "compare_distances: " << path << " line " << d.size() + 1 << " is not a distance: '" << line << "'\n";
      return false;
    }
    d.push_back(x);
  }
  return true;
}

int main(int argc, char** argv)
{
  if(argc != 4) { std::cerr << "usage: compare_distances A B TOLERANCE\n"; return 2; }
  std::vector<double> a, b;
  if(!read_distances(argv[1], a) || !read_distances(argv[2], b)) return 1;
  if(a.size() != b.size() || a.empty()) {
    std::cerr << "compare_distances: " << a.size() << " lines in " << argv[1] << ", " << b.size() << " in " << argv[2] << "\n";
    return 1;
  }
  double scale = 0;
  for(double x : a) if(std::isfinite(x)) scale = std::fmax(scale, x);
  const double tolerance = std::atof(argv[3]) * scale;
  std::size_t worst = 0;
  double worst_difference = 0;
  for(std::size_t i = 0; i < a.size(); ++i) {
    if(std::isinf(a[i]) != std::isinf(b[i])) {
      std::cerr << "compare_distances: line " << i + 1 << ": " << a[i] << " and " << b[i] << "\n";
      return 1;
    }
    const double difference = std::isinf(a[i]) ? 0 : std::fabs(a[i] - b[i]);
    if(difference > worst_difference) { worst_difference = difference; worst = i; }
  }
  if(worst_difference > tolerance) {
    std::cerr << "compare_distances: line " << worst + 1 << ": " << a[worst] << " and " << b[worst]
              << " differ by " << worst_difference << " > " << tolerance << "\n";
    return 1;
  }
  std::cout << "compare_distances: " << a.size() << " lines agree, largest difference " << worst_difference
            << " (tolerance " << tolerance << ")\n";
  return 0;
}
