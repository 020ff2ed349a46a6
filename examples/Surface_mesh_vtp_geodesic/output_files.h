// All-or-nothing output for the command-line tool.
//
// Every output -- files and standard output -- is declared first and checked
// before any work: a file name must be non-empty, name no directory, lie in
// an existing directory, and differ from the input and from every other
// output (same device and inode, or for a file that does not exist yet the
// same resolved path).  At the end, commit() writes each regular file to a
// temporary file created with mkstemp next to it, then the other targets
// (devices, pipes, standard output), and renames the temporaries over their
// targets only once everything was written and closed without an error.
// On any failure the temporaries are removed and every target is left as it
// was; the caller gets a one-line message.

#ifndef SMVG_EXAMPLE_OUTPUT_FILES_H
#define SMVG_EXAMPLE_OUTPUT_FILES_H

#include <cerrno>
#include <climits>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace Smvg_example {

struct Write_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// printf to a stream, every call checked: the first failure throws.
class Checked_writer
{
public:
  explicit Checked_writer(std::FILE* out) : m_out(out) {}

#if defined(__GNUC__)
  __attribute__((format(printf, 2, 3)))
#endif
  void print(const char* format, ...)
  {
    va_list args;
    va_start(args, format);
    const int n = std::vfprintf(m_out, format, args);
    va_end(args);
    if(n < 0) throw Write_error(std::strerror(errno));
  }
  void put(const char* text)
  {
    if(std::fputs(text, m_out) == EOF) throw Write_error(std::strerror(errno));
  }
  void write(const void* data, std::size_t bytes)
  {
    if(std::fwrite(data, 1, bytes, m_out) != bytes) throw Write_error(std::strerror(errno));
  }

private:
  std::FILE* m_out;
};

// Where a path points: its device and inode if it exists, else its resolved path.
struct File_identity
{
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string resolved;
  bool operator==(const File_identity& o) const
  {
    return exists == o.exists && (exists ? device == o.device && inode == o.inode : resolved == o.resolved);
  }
};

inline std::string directory_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

inline std::string base_name_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

inline std::string real_path(const std::string& path)
{
  char buffer[PATH_MAX];
  return ::realpath(path.c_str(), buffer) ? std::string(buffer) : std::string();
}

class Output_files
{
public:
  typedef std::function<void(Checked_writer&)> Writer;

  // The identity of an input file, which no output may be; `role` names it in messages.
  void protect(const std::string& input, const std::string& role = "the input mesh")
  {
    struct stat st;
    if(::stat(input.c_str(), &st) == 0) m_protected.push_back({identity(input), role});
  }

  // Checks the target `path` of `option` now, to fail before any work; its
  // content comes from `write` at commit().
  void add(const std::string& option, const std::string& path, Writer write)
  {
    if(path.empty()) throw std::invalid_argument(option + " takes a file name, not an empty string");
    if(path.back() == '/') throw std::invalid_argument(option + " " + path + ": not a file name (it ends with '/')");
    Target t{option, path, std::move(write), false, std::string(), std::string()};
    struct stat st;
    if(::stat(path.c_str(), &st) == 0) {
      if(S_ISDIR(st.st_mode)) throw std::invalid_argument(option + " " + path + " is a directory");
      t.direct = !S_ISREG(st.st_mode);
      t.final_path = t.direct ? path : real_path(path);   // a symbolic link is followed, not replaced
      if(t.final_path.empty()) throw std::invalid_argument(option + " " + path + ": cannot resolve the path");
    } else {
      const std::string directory = directory_of(path);
      if(::stat(directory.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw std::invalid_argument(option + " " + path + ": the directory " + directory + " does not exist");
      t.final_path = path;
    }
    const File_identity id = identity(path);
    for(const Protected& p : m_protected)
      if(p.id == id) throw std::invalid_argument(option + " " + path + " is " + p.role + ": it would be overwritten");
    for(std::size_t i = 0; i < m_targets.size(); ++i)
      if(m_ids[i] == id)
        throw std::invalid_argument(option + " " + path + " is the same file as " + m_targets[i].option + " " +
                                    m_targets[i].path);
    m_targets.push_back(std::move(t));
    m_ids.push_back(id);
  }

  // Standard output, written after the files and before they are renamed.
  void add_standard_output(Writer write) { m_standard_output.push_back(std::move(write)); }

  // Writes everything or nothing; throws Write_error with a one-line message.
  void commit()
  {
    try {
      for(Target& t : m_targets)
        if(!t.direct) write_temporary(t);
      for(Target& t : m_targets)
        if(t.direct) write_direct(t);
      if(!m_standard_output.empty()) {
        Checked_writer out(stdout);
        try {
          for(const Writer& w : m_standard_output) w(out);
        } catch(const Write_error& e) {
          throw Write_error(std::string("cannot write to standard output: ") + e.what());
        }
        if(std::fflush(stdout) != 0 || std::ferror(stdout))
          throw Write_error(std::string("cannot write to standard output: ") + std::strerror(errno));
      }
    } catch(...) {
      remove_temporaries();
      throw;
    }
    for(std::size_t i = 0; i < m_targets.size(); ++i) {
      Target& t = m_targets[i];
      if(t.direct) continue;
      if(std::rename(t.temporary.c_str(), t.final_path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        remove_temporaries();
        throw Write_error("cannot replace " + t.path + ": " + reason +
                          (i > 0 ? " (the outputs before it were written)" : ""));
      }
      t.temporary.clear();
    }
  }

  ~Output_files() { remove_temporaries(); }

private:
  struct Target
  {
    std::string option, path;
    Writer write;
    bool direct;             // not a regular file: written in place
    std::string final_path;  // the regular file replaced (symbolic links resolved)
    std::string temporary;
  };

  static File_identity identity(const std::string& path)
  {
    File_identity id;
    struct stat st;
    if(::stat(path.c_str(), &st) == 0) {
      id.exists = true;
      id.device = st.st_dev;
      id.inode = st.st_ino;
    } else {
      id.resolved = real_path(directory_of(path)) + "/" + base_name_of(path);
    }
    return id;
  }

  void write_temporary(Target& t)
  {
    std::string name = directory_of(t.final_path) + "/." + base_name_of(t.final_path) + ".XXXXXX";
    const int fd = ::mkstemp(&name[0]);
    if(fd < 0) throw Write_error("cannot write " + t.path + ": " + std::strerror(errno));
    t.temporary = name;
    const mode_t mask = ::umask(0);   // mkstemp makes 0600; the output gets what open() would give
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    std::FILE* out = ::fdopen(fd, "w");
    if(!out) {
      ::close(fd);
      throw Write_error("cannot write " + t.path + ": " + std::strerror(errno));
    }
    finish(t, out, true);
  }

  void write_direct(Target& t)
  {
    std::FILE* out = std::fopen(t.path.c_str(), "w");
    if(!out) throw Write_error("cannot write " + t.path + ": " + std::strerror(errno));
    finish(t, out, false);
  }

  static void finish(Target& t, std::FILE* out, bool sync)
  {
    std::string error;
    try {
      Checked_writer w(out);
      t.write(w);
      if(std::fflush(out) != 0) error = std::strerror(errno);
      else if(sync && ::fsync(::fileno(out)) != 0) error = std::strerror(errno);
    } catch(const Write_error& e) {
      error = e.what();
    }
    if(std::fclose(out) != 0 && error.empty()) error = std::strerror(errno);
    if(!error.empty()) throw Write_error("cannot write " + t.path + ": " + error);
  }

  void remove_temporaries()
  {
    for(Target& t : m_targets)
      if(!t.temporary.empty()) {
        ::unlink(t.temporary.c_str());
        t.temporary.clear();
      }
  }

  struct Protected
  {
    File_identity id;
    std::string role;
  };
  std::vector<Protected> m_protected;
  std::vector<Target> m_targets;
  std::vector<File_identity> m_ids;
  std::vector<Writer> m_standard_output;
};

} // namespace Smvg_example

#endif // SMVG_EXAMPLE_OUTPUT_FILES_H
