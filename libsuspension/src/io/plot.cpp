// PNG figures through gnuplot (see plot.hpp). One data file per series and one script
// in a private temporary directory; gnuplot draws the PNG there, the PNG is checked to be
// complete (gnuplot exits 0 when its PNG write fails, e.g. on a full disk, leaving a
// truncated file), and its bytes are written to the final path atomically with the
// checked writer, so a failed plot never leaves a broken picture behind and says why.
// gnuplot is started without a shell (posix_spawnp, argv), and every string in the script is
// a single-quoted gnuplot literal: no file name or title can become a command.
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/plot.hpp>
#include <suspension/core/temp_dir.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;  // POSIX: the environment gnuplot inherits

namespace suspension::plot {
namespace {

// A gnuplot string literal of `text`, in single quotes: gnuplot substitutes backquoted
// commands (`cmd`) inside double-quoted strings and not inside single-quoted ones, whose only
// escape is '' for one quote. So a title, or a path of the temporary directory ($TMPDIR),
// holding quotes, backquotes, $ or spaces is drawn as written and never becomes a command.
std::string quote(const std::string& text) {
  std::string out = "'";
  for (char ch : text) {
    if (ch == '\'') out += '\'';
    out += ch;
  }
  return out + "'";
}

// Runs `gnuplot ARGS...` (found on PATH) without a shell: the arguments reach gnuplot as
// they are. stdin is /dev/null; stdout and stderr go to `log`. Returns gnuplot's exit status,
// or -1 when it could not be started or did not exit normally (a signal).
int run_gnuplot(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> words{"gnuplot"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) return -1;
  const std::string log_path = log.string();
  int rc = posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (rc == 0) rc = posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (rc == 0) rc = posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  if (rc == 0) rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;  // e.g. ENOENT: no gnuplot on PATH
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write_series(const Series& s, const std::filesystem::path& file) {
  std::ostringstream out;
  out.precision(17);
  const bool errors = !s.y_error.empty();
  if (s.x.size() != s.y.size() || (errors && s.y_error.size() != s.y.size())) {
    throw Error("plot: series '" + s.title + "' has x, y and error lists of different lengths");
  }
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      out << "\n";  // a gap: gnuplot breaks the line there
      continue;
    }
    out << s.x[i] << ' ' << s.y[i];
    if (errors) out << ' ' << s.y_error[i];
    out << '\n';
  }
  write_file(file, out.str());
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A complete PNG: the signature, and the IEND chunk (length 0, type, CRC) at the end.
bool complete_png(const std::string& bytes) {
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  static const std::string end("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() >= signature.size() + end.size() && bytes.compare(0, signature.size(), signature) == 0 &&
         bytes.compare(bytes.size() - end.size(), end.size(), end) == 0;
}

void write_panel(std::ostream& script, const Figure& f, const std::filesystem::path& dir,
                 int panel) {
  script << "reset\nset grid\nset key top left box opaque\nset tics nomirror\n";
  if (!f.title.empty()) script << "set title " << quote(f.title) << "\n";
  script << "set xlabel " << quote(f.x_label) << "\nset ylabel " << quote(f.y_label) << "\n";
  if (f.log_x) script << "set logscale x\n";
  if (f.log_y) script << "set logscale y\n";
  if (!f.x_range.empty()) script << "set xrange " << f.x_range << "\n";
  if (!f.y_range.empty()) script << "set yrange " << f.y_range << "\n";
  if (!f.extra_commands.empty()) script << f.extra_commands << "\n";
  if (f.series.empty()) {
    script << "set label 1 'no data' at graph 0.5, graph 0.5 center\nplot NaN notitle\n";
    return;
  }
  script << "plot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const auto& s = f.series[i];
    std::ostringstream name;
    name << 'p' << panel << 's' << i << ".dat";
    const auto data = dir / name.str();
    write_series(s, data);
    const char* using_columns = s.y_error.empty() ? "1:2" : "1:2:3";
    script << (i ? ", \\\n     " : "") << quote(data.string()) << " using " << using_columns
           << " with " << s.style << ' ' << s.extra << " title " << quote(s.title);
  }
  script << "\n";
}

void render(const std::vector<Figure>& panels, int rows, int cols,
            const std::filesystem::path& png) {
  if (!available()) {
    throw Error("cannot draw " + png.string() +
                ": gnuplot with the pngcairo terminal is not installed (Debian package gnuplot-nox)");
  }
  TempDir dir("plot");
  const int width = panels.empty() ? 900 : panels.front().width * cols;
  const int height = panels.empty() ? 600 : panels.front().height * rows;
  const auto drawn = dir.path() / "figure.png";
  const auto script_path = dir.path() / "figure.gp";
  {
    std::ostringstream script;
    script << "set terminal pngcairo size " << width << "," << height
           << " enhanced font 'DejaVu Sans,11'\n";
    script << "set output " << quote(drawn.string()) << "\n";
    if (rows * cols > 1) script << "set multiplot layout " << rows << "," << cols << "\n";
    for (std::size_t p = 0; p < panels.size(); ++p) {
      write_panel(script, panels[p], dir.path(), static_cast<int>(p));
    }
    if (rows * cols > 1) script << "unset multiplot\n";
    script << "set output\n";
    write_file(script_path, script.str());
  }
  const auto log = dir.path() / "gnuplot.log";
  if (run_gnuplot({script_path.string()}, log) != 0) {
    throw Error("gnuplot failed drawing " + png.string() + ": " + read_bytes(log));
  }
  const std::string bytes = read_bytes(drawn);
  if (!complete_png(bytes)) {
    // gnuplot does not report a failed PNG write: the file is missing or cut short.
    throw WriteError("cannot draw " + png.string() + ": gnuplot wrote " + std::to_string(bytes.size()) +
                         " bytes of an incomplete PNG to " + drawn.string() +
                         " (is the file system of the temporary directory full, or a file-size limit set?) " +
                         read_bytes(log) + "; " + png.string() + " is unchanged",
                     png.string(), 0);
  }
  write_text_atomically(png, bytes);
}

}  // namespace

bool available() {
  // gnuplot exits non-zero on an unknown terminal; a missing gnuplot cannot be started.
  static const bool found = [] {
    try {
      TempDir dir("plot");
      write_file(dir.path() / "probe.gp", "set terminal pngcairo\n");
      return run_gnuplot({(dir.path() / "probe.gp").string()}, dir.path() / "probe.log") == 0;
    } catch (const Error&) {
      return false;  // no temporary directory: no plots either
    }
  }();
  return found;
}

void to_png(const Figure& figure, const std::filesystem::path& png) {
  render({figure}, 1, 1, png);
}

void to_png(const std::vector<Figure>& panels, int rows, int cols,
            const std::filesystem::path& png) {
  if (rows < 1 || cols < 1 || static_cast<int>(panels.size()) > rows * cols) {
    throw Error("plot: " + std::to_string(panels.size()) + " panels do not fit a " +
                std::to_string(rows) + " x " + std::to_string(cols) + " layout");
  }
  render(panels, rows, cols, png);
}

}  // namespace suspension::plot
