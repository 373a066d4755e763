// Reading a mu_r(c) table to fit: CSV or HDF5 (see fit.hpp read_table, README "Tables").
#include <suspension/io/hdf5.hpp>
#include <suspension/fit.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

namespace suspension::closure {
namespace {

bool is_hdf5(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, sizeof signature);
  static const char expected[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  return in.gcount() == 8 && std::equal(signature, signature + 8, expected);
}

std::string trim(const std::string& text) {
  std::size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  return text.substr(a, b - a);
}

// Split a CSV line on ',' or ';' (or on blanks when it has neither).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  const bool delimited = line.find_first_of(",;") != std::string::npos;
  if (delimited) {
    std::string field;
    for (char ch : line) {
      if (ch == ',' || ch == ';') {
        fields.push_back(trim(field));
        field.clear();
      } else {
        field += ch;
      }
    }
    fields.push_back(trim(field));
  } else {
    std::istringstream in(line);
    std::string field;
    while (in >> field) fields.push_back(field);
  }
  return fields;
}

bool parse_number(const std::string& text, double& value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

std::string lower(std::string text) {
  for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return text;
}

FitData read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "<file>", path.string(), "a readable CSV file", "cannot be opened");
  FitData data;
  data.source = path.string();
  std::size_t column_c = 0, column_mu = 1, column_sigma = 2;
  bool header_seen = false, data_seen = false;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    const std::size_t comment = line.find('#');
    if (comment != std::string::npos) line.erase(comment);
    line = trim(line);
    if (line.empty()) continue;
    const std::vector<std::string> fields = fields_of(line);
    const std::string where = "line " + std::to_string(line_number);
    double probe = 0.0;
    if (!parse_number(fields[0], probe)) {
      if (header_seen || data_seen) {
        throw InputError(path.string(), where + ", column 1", fields[0], "a number",
                         "is not a number (only one header line is allowed, before the data)");
      }
      header_seen = true;
      // Name the columns by the header: c, mu_r, sigma (or mu_r_stderr, stderr).
      const auto find = [&](const std::vector<std::string>& names) -> std::size_t {
        for (std::size_t i = 0; i < fields.size(); ++i) {
          for (const std::string& name : names) {
            if (lower(fields[i]) == name) return i;
          }
        }
        return fields.size();
      };
      column_c = find({"c", "concentration"});
      column_mu = find({"mu_r", "relative_viscosity"});
      column_sigma = find({"sigma", "mu_r_stderr", "stderr", "mu_r_sigma"});
      if (column_c == fields.size() || column_mu == fields.size() || column_sigma == fields.size()) {
        throw InputError(path.string(), where + " (header)", line,
                         "columns named c, mu_r and sigma (or mu_r_stderr)",
                         "does not name the three columns");
      }
      continue;
    }
    const std::size_t needed = std::max({column_c, column_mu, column_sigma}) + 1;
    if (fields.size() < needed) {
      throw InputError(path.string(), where, line,
                       std::to_string(needed) + " columns (c, mu_r, sigma)", "has too few columns");
    }
    double values[3] = {};
    const std::size_t columns[3] = {column_c, column_mu, column_sigma};
    for (int j = 0; j < 3; ++j) {
      if (!parse_number(fields[columns[j]], values[j])) {
        throw InputError(path.string(), where + ", column " + std::to_string(columns[j] + 1),
                         fields[columns[j]], "a number", "is not a number");
      }
    }
    data.c.push_back(values[0]);
    data.mu_r.push_back(values[1]);
    data.sigma.push_back(values[2]);
    data_seen = true;
  }
  if (data.c.empty()) {
    throw InputError(path.string(), "<data>", "no rows", "rows of c, mu_r, sigma", "holds no data");
  }
  return data;
}

FitData read_hdf5(const std::filesystem::path& path, const std::string& group) {
  h5::File file = h5::File::open_read(path);
  FitData data;
  data.source = path.string() + ":" + group;
  const std::string prefix = group.empty() || group.back() != '/' ? group + "/" : group;
  const auto dataset = [&](const std::string& name) {
    const std::string full = prefix + name;
    if (!file.exists(full)) {
      throw InputError(path.string(), full, "<absent>",
                       "datasets " + prefix + "c, " + prefix + "mu_r, " + prefix + "mu_r_stderr",
                       "is missing");
    }
    return file.read_doubles(full);
  };
  data.c = dataset("c");
  data.mu_r = dataset("mu_r");
  data.sigma = dataset("mu_r_stderr");
  if (data.mu_r.size() != data.c.size() || data.sigma.size() != data.c.size()) {
    throw InputError(path.string(), prefix + "mu_r, " + prefix + "mu_r_stderr",
                     std::to_string(data.mu_r.size()) + ", " + std::to_string(data.sigma.size()) +
                         " values",
                     std::to_string(data.c.size()) + " values each (as " + prefix + "c)",
                     "differ in length");
  }
  return data;
}

}  // namespace

FitData read_table(const std::filesystem::path& path, const std::string& hdf5_group) {
  if (!std::filesystem::exists(path)) {
    throw InputError(path.string(), "<file>", path.string(), "an existing CSV or HDF5 table",
                     "does not exist");
  }
  // A pipe or other stream can be read once only: it is taken as CSV.
  const bool hdf5 = std::filesystem::is_regular_file(path) && is_hdf5(path);
  return hdf5 ? read_hdf5(path, hdf5_group) : read_csv(path);
}

}  // namespace suspension::closure
