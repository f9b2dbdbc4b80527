// contourlab-docgen: build-time generator of the man pages and the bash completion.
//   contourlab-docgen man SOURCE.md TABLE.tsv VERSION DATE OUT.1
//   contourlab-docgen bash TEMPLATE.bash.in TABLE.tsv OUT.bash
// TABLE.tsv is `contourlab-cli --commands` (one line per command: name, synopsis,
// summary, words, options, separated by tabs), so the page and the completion list
// exactly the commands the program dispatches.
//
// The man source is a small Markdown subset (docs/man/README.md):
//   % NAME SECTION            title line (first line)
//   # HEADING / ## SUB        .SH / .SS
//   - item                    bullet
//   `term`  + next line ": text"  tagged paragraph (.TP), for options
//   4-space indent            verbatim block
//   `code`, **bold**, *italic*
//   @COMMANDS@ alone          the command table as tagged paragraphs
//   @VERSION@                 the version string
// Everything else is running text; a blank line starts a new paragraph.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Row {
  std::string name, synopsis, summary, words, options;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string readFile(const std::string& name) {
  std::ifstream in(name, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<Row> readTable(const std::string& name) {
  std::vector<Row> rows;
  std::istringstream in(readFile(name));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    auto f = split(line, '\t');
    if (f.size() != 5) throw std::runtime_error(name + ":" + std::to_string(n) + ": expected 5 tab-separated fields");
    rows.push_back({f[0], f[1], f[2], f[3], f[4]});
  }
  if (rows.empty()) throw std::runtime_error(name + ": no commands");
  return rows;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

// groff escapes for text: backslash, and minus signs that must stay ASCII (options,
// file names) when `literal` is set.
std::string esc(const std::string& s, bool literal) {
  std::string out;
  for (char c : s) {
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-' && literal) {
      out += "\\-";
    } else {
      out += c;
    }
  }
  return out;
}

// Inline Markdown: `code` bold with ASCII minus, **bold**, *italic*.
std::string inlineMd(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    if (s[i] == '`') {
      size_t e = s.find('`', i + 1);
      if (e != std::string::npos) {
        out += "\\fB" + esc(s.substr(i + 1, e - i - 1), true) + "\\fR";
        i = e + 1;
        continue;
      }
    }
    if (s.compare(i, 2, "**") == 0) {
      size_t e = s.find("**", i + 2);
      if (e != std::string::npos) {
        out += "\\fB" + inlineMd(s.substr(i + 2, e - i - 2)) + "\\fR";
        i = e + 2;
        continue;
      }
    }
    if (s[i] == '*' && i + 1 < s.size() && s[i + 1] != ' ') {
      size_t e = s.find('*', i + 1);
      if (e != std::string::npos) {
        out += "\\fI" + inlineMd(s.substr(i + 1, e - i - 1)) + "\\fR";
        i = e + 1;
        continue;
      }
    }
    out += esc(std::string(1, s[i]), false);
    ++i;
  }
  return out;
}

// A text line must not start with a control character.
std::string textLine(const std::string& s) {
  if (!s.empty() && (s[0] == '.' || s[0] == '\'')) return "\\&" + s;
  return s;
}

std::string trimLeft(const std::string& s) {
  size_t p = s.find_first_not_of(' ');
  return p == std::string::npos ? std::string() : s.substr(p);
}

std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

// "--out=DIR --quiet" -> "--out DIR, --quiet" for the page.
std::string optionsText(const std::string& options) {
  std::string out;
  for (const std::string& o : split(options, ' ')) {
    if (o.empty()) continue;
    if (!out.empty()) out += ", ";
    auto eq = o.find('=');
    if (eq == std::string::npos) {
      out += "\\fB" + esc(o, true) + "\\fR";
    } else {
      out += "\\fB" + esc(o.substr(0, eq), true) + "\\fR \\fI" + esc(o.substr(eq + 1), true) + "\\fR";
    }
  }
  return out;
}

std::string man(const std::string& src, const std::vector<Row>& rows, const std::string& version,
                const std::string& date) {
  std::istringstream in(replaceAll(src, "@VERSION@", version));
  std::string line;
  std::ostringstream out;
  if (!std::getline(in, line) || line.rfind("% ", 0) != 0) throw std::runtime_error("first line must be '% NAME SECTION'");
  auto title = split(line.substr(2), ' ');
  if (title.size() != 2) throw std::runtime_error("first line must be '% NAME SECTION'");
  out << ".\\\" Generated by contourlab-docgen from docs/man; do not edit.\n";
  out << ".TH " << esc(upper(title[0]), true) << " " << title[1] << " \"" << date << "\" \"ContourLab "
      << version << "\" \"ContourLab manual\"\n";
  // No hyphenation and a ragged right margin: option and file names must not be
  // split ("--max-sam- ples") or spread apart.
  out << ".nh\n.ad l\n";
  bool inPara = false;  // running text since the last break
  std::string section;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty()) {
      inPara = false;
      continue;
    }
    if (l.rfind("## ", 0) == 0) {
      out << ".SS " << inlineMd(l.substr(3)) << "\n";
      inPara = true;
      continue;
    }
    if (l.rfind("# ", 0) == 0) {
      section = upper(l.substr(2));
      out << ".SH " << esc(section, false) << "\n";
      inPara = true;
      continue;
    }
    if (l == "@COMMANDS@") {
      for (const Row& r : rows) {
        out << ".TP\n\\fB" << esc(r.name, true) << "\\fR " << inlineMd("`" + r.synopsis + "`").replace(0, 3, "\\fI")
            << "\n"
            << textLine(inlineMd(r.summary)) << ".\n";
        if (!r.options.empty()) out << ".br\nOptions: " << optionsText(r.options) << ".\n";
      }
      inPara = true;
      continue;
    }
    if (l.rfind("    ", 0) == 0) {
      out << ".PP\n.RS 4\n.nf\n";
      for (; i < lines.size() && (lines[i].rfind("    ", 0) == 0 || lines[i].empty()); ++i) {
        if (lines[i].empty()) {
          // a blank line inside a block only if the block goes on
          if (i + 1 < lines.size() && lines[i + 1].rfind("    ", 0) == 0) out << "\n";
          continue;
        }
        out << "\\&" << esc(lines[i].substr(4), true) << "\n";
      }
      --i;
      out << ".fi\n.RE\n";
      inPara = false;
      continue;
    }
    if (l.rfind("- ", 0) == 0) {
      out << ".IP \\(bu 2\n" << textLine(inlineMd(l.substr(2))) << "\n";
      inPara = true;
      continue;
    }
    if (l.size() > 2 && l.front() == '`' && l.back() == '`' && i + 1 < lines.size() && lines[i + 1].rfind(": ", 0) == 0) {
      out << ".TP\n" << inlineMd(l) << "\n";
      ++i;
      out << textLine(inlineMd(trimLeft(lines[i].substr(1)))) << "\n";
      // continuation lines of the description, indented
      while (i + 1 < lines.size() && lines[i + 1].rfind("  ", 0) == 0 && lines[i + 1].rfind("    ", 0) != 0) {
        ++i;
        out << textLine(inlineMd(trimLeft(lines[i]))) << "\n";
      }
      inPara = true;
      continue;
    }
    if (section == "NAME") {
      // The whatis line: "name \- summary", plain text.
      out << replaceAll(esc(l, false), " - ", " \\- ") << "\n";
      continue;
    }
    if (!inPara) {
      out << ".PP\n";
      inPara = true;
    }
    out << textLine(inlineMd(l)) << "\n";
  }
  return out.str();
}

// Bash: @COMMANDS@ the names; @WORDS@ and @OPTIONS@ case branches per command.
std::string bash(const std::string& tmpl, const std::vector<Row>& rows) {
  std::string names, words, options;
  for (const Row& r : rows) {
    names += (names.empty() ? "" : " ") + r.name;
    if (!r.words.empty()) words += "    " + r.name + ") echo '" + r.words + "' ;;\n";
    if (!r.options.empty()) options += "    " + r.name + ") echo '" + r.options + "' ;;\n";
  }
  std::string s = replaceAll(tmpl, "@COMMANDS@", names);
  s = replaceAll(s, "@WORDS@\n", words);
  s = replaceAll(s, "@OPTIONS@\n", options);
  return s;
}

void writeFile(const std::string& name, const std::string& text) {
  std::ofstream out(name, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + name);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> a(argv + 1, argv + argc);
    if (a.size() == 6 && a[0] == "man") {
      writeFile(a[5], man(readFile(a[1]), readTable(a[2]), a[3], a[4]));
      return 0;
    }
    if (a.size() == 4 && a[0] == "bash") {
      writeFile(a[3], bash(readFile(a[1]), readTable(a[2])));
      return 0;
    }
    std::cerr << "usage: contourlab-docgen man SOURCE.md TABLE.tsv VERSION DATE OUT.1\n"
                 "       contourlab-docgen bash TEMPLATE.bash.in TABLE.tsv OUT.bash\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "contourlab-docgen: " << e.what() << "\n";
    return 1;
  }
}
