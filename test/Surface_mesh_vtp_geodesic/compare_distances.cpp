// compare_distances A B TOLERANCE: the command-line tests' comparison of two
// distance files (one distance per line, "inf" where unreachable): the same
// number of lines, "inf" at the same lines, and every other pair within
// TOLERANCE x the largest finite distance of A.  Exit 0 if they agree, else 1
// with the worst line on standard error.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

static bool read_distances(const char* path, std::vector<double>& d)
{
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
