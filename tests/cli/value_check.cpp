// cli_value_check FILE KEY EXPECTED REL_TOL: checks one number of a CLI output
// against a value derived by hand (an analytic law or a paper's number), so a
// golden file is not only a snapshot of our own output. Exit 0 when
// |actual - expected| <= REL_TOL * |expected| (or <= REL_TOL when expected is 0).
//   FILE.json (or any file starting with '{' / '['):
//     KEY "/a/b/0"   the number at that JSON pointer
//     KEY "#/a/b"    the size of the array or object there
//   anything else is CSV with a header line:
//     KEY "col@N"    column col of data row N (1 = first row after the header)
//     KEY "col@last" the last row;  "col@mean" the mean over all rows
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  return out;
}

[[noreturn]] void die(const std::string& m) {
  std::cerr << "cli_value_check: " << m << "\n";
  std::exit(2);
}

double jsonValue(const std::string& text, const std::string& key) {
  nlohmann::json j = nlohmann::json::parse(text);
  const bool size = key.rfind('#', 0) == 0;
  const nlohmann::json& v = j.at(nlohmann::json::json_pointer(size ? key.substr(1) : key));
  if (size) return static_cast<double>(v.size());
  if (!v.is_number()) die(key + " is not a number: " + v.dump());
  return v.get<double>();
}

double csvValue(const std::string& text, const std::string& key) {
  const auto at = key.find('@');
  if (at == std::string::npos) die("CSV key needs col@row: " + key);
  const std::string col = key.substr(0, at), row = key.substr(at + 1);
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) die("empty CSV");
  const auto head = splitCsv(line);
  std::size_t c = head.size();
  for (std::size_t i = 0; i < head.size(); ++i)
    if (head[i] == col) c = i;
  if (c == head.size()) die("no column " + col);
  std::vector<double> values;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = splitCsv(line);
    if (c >= cells.size()) die("short row: " + line);
    values.push_back(std::strtod(cells[c].c_str(), nullptr));
  }
  if (values.empty()) die("no data rows");
  if (row == "last") return values.back();
  if (row == "mean") {
    double s = 0;
    for (double v : values) s += v;
    return s / static_cast<double>(values.size());
  }
  const long n = std::strtol(row.c_str(), nullptr, 10);
  if (n < 1 || static_cast<std::size_t>(n) > values.size()) die("no data row " + row);
  return values[static_cast<std::size_t>(n - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) die("usage: cli_value_check FILE KEY EXPECTED REL_TOL");
  std::ifstream f(argv[1], std::ios::binary);
  if (!f) die(std::string("cannot open ") + argv[1]);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str(), key = argv[2];
  const double expected = std::strtod(argv[3], nullptr), tol = std::strtod(argv[4], nullptr);
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool json = first != std::string::npos && (text[first] == '{' || text[first] == '[');
  double actual = 0;
  try {
    actual = json ? jsonValue(text, key) : csvValue(text, key);
  } catch (const std::exception& e) {
    die(key + ": " + e.what());
  }
  const double bound = expected == 0 ? tol : tol * std::fabs(expected);
  const bool ok = std::fabs(actual - expected) <= bound;
  std::cout.precision(10);
  std::cout << (ok ? "ok   " : "FAIL ") << argv[1] << " " << key << " = " << actual << ", derived by hand "
            << expected << " (tolerance " << bound << ")\n";
  return ok ? 0 : 1;
}
