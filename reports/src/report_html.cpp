// The self-contained HTML report (report/index.html): report.md's text turned into HTML, every
// figure embedded as a data: URI, tables sortable by a click on a column's header, and a
// self-test (index.html#selftest) a headless browser can run and read back from the DOM.
#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>

#include <moshape/core/errors.hpp>
#include <moshape/core/text.hpp>

#include "report_model.hpp"

namespace moshape::detail {
namespace {

namespace fs = std::filesystem;

std::string base64(const std::string& bytes) {
  namespace it = boost::archive::iterators;
  using Encoder = it::base64_from_binary<it::transform_width<std::string::const_iterator, 6, 8>>;
  std::string text(Encoder(bytes.begin()), Encoder(bytes.end()));
  text.append((3 - bytes.size() % 3) % 3, '=');
  return text;
}

std::string escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Inline markdown of report.md: `code`, **strong**, *emphasis*, [text](link); the rest escaped.
std::string inline_html(std::string_view text) {
  std::string out;
  std::size_t i = 0;
  const auto closing = [&](std::string_view mark, std::size_t from) {
    return text.find(mark, from);
  };
  while (i < text.size()) {
    if (text[i] == '`') {
      const std::size_t end = closing("`", i + 1);
      if (end != std::string_view::npos) {
        out += "<code>" + escape(text.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    }
    if (text.substr(i, 2) == "**") {
      const std::size_t end = closing("**", i + 2);
      if (end != std::string_view::npos) {
        out += "<strong>" + inline_html(text.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
        continue;
      }
    }
    if (text[i] == '*' && i + 1 < text.size() && text[i + 1] != ' ') {
      const std::size_t end = closing("*", i + 1);
      if (end != std::string_view::npos) {
        out += "<em>" + inline_html(text.substr(i + 1, end - i - 1)) + "</em>";
        i = end + 1;
        continue;
      }
    }
    if (text[i] == '[') {
      const std::size_t middle = closing("](", i + 1);
      const std::size_t end = middle == std::string_view::npos ? middle : closing(")", middle);
      if (end != std::string_view::npos &&
          text.substr(i + 1, middle - i - 1).find(']') == std::string_view::npos) {
        out += "<a href=\"" + escape(text.substr(middle + 2, end - middle - 2)) + "\">" +
               inline_html(text.substr(i + 1, middle - i - 1)) + "</a>";
        i = end + 1;
        continue;
      }
    }
    if (text[i] == '\\' && i + 1 < text.size() && text[i + 1] == '|') {
      out += '|';
      i += 2;
      continue;
    }
    out += escape(text.substr(i, 1));
    ++i;
  }
  return out;
}

// The cells of a markdown table row "| a | b |" ("\|" inside a cell is a bar).
std::vector<std::string> table_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += "\\|";
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return cells;
}

std::string figure_html(const std::string& line, const fs::path& folder,
                        const std::string& caption) {
  const std::size_t middle = line.find("](");
  const std::string alt = line.substr(2, middle - 2);
  const std::string file = line.substr(middle + 2, line.size() - middle - 3);
  std::ifstream in(folder / file, std::ios::binary);
  if (!in) throw Error("cannot read figure " + (folder / file).string() + " for index.html");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "<figure><img alt=\"" + escape(alt) + "\" data-file=\"" + escape(file) +
         "\" src=\"data:image/png;base64," + base64(bytes) + "\"><figcaption>" +
         inline_html(caption) + "</figcaption></figure>\n";
}

// Sorting on a header click (numbers by value, "–" last, text alphabetically), the error log
// and the self-test: every figure decoded, every table sortable, a sort that orders its column.
constexpr const char* script = R"JS(
var moshapeErrors = [];
window.addEventListener('error', function (e) { moshapeErrors.push(String(e.message)); });
function cellValue(row, column) {
  var text = row.cells[column] ? row.cells[column].textContent.trim() : '';
  var number = parseFloat(text.replace('−', '-'));
  return isNaN(number) ? { text: text, number: null } : { text: text, number: number };
}
function compareValues(a, b) {
  if (a.number !== null && b.number !== null) return a.number - b.number;
  if (a.number !== null) return -1;
  if (b.number !== null) return 1;
  return a.text.localeCompare(b.text);
}
function sortTable(table, column) {
  var body = table.tBodies[0];
  var rows = Array.prototype.slice.call(body.rows);
  var ascending = table.getAttribute('data-sorted') !== column + ':asc';
  rows.sort(function (x, y) {
    var order = compareValues(cellValue(x, column), cellValue(y, column));
    return ascending ? order : -order;
  });
  rows.forEach(function (row) { body.appendChild(row); });
  table.setAttribute('data-sorted', column + (ascending ? ':asc' : ':desc'));
}
document.querySelectorAll('table.sortable').forEach(function (table) {
  Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, column) {
    th.addEventListener('click', function () { sortTable(table, column); });
  });
});
function selfTest() {
  var problems = moshapeErrors.slice();
  var images = document.querySelectorAll('img');
  images.forEach(function (img) {
    if (!img.complete || img.naturalWidth === 0) problems.push('figure not shown: ' + img.alt);
  });
  var tables = document.querySelectorAll('table.sortable');
  var sorted = 0;
  tables.forEach(function (table) {
    if (table.tBodies[0].rows.length < 2) return;
    var column = table.tHead.rows[0].cells.length > 1 ? 1 : 0;
    table.tHead.rows[0].cells[column].dispatchEvent(new MouseEvent('click'));
    var rows = table.tBodies[0].rows;
    for (var i = 1; i < rows.length; ++i) {
      if (compareValues(cellValue(rows[i - 1], column), cellValue(rows[i], column)) > 0) {
        problems.push('a click did not sort column ' + column + ' of a table');
        return;
      }
    }
    ++sorted;
  });
  var result = document.createElement('pre');
  result.id = 'selftest';
  result.textContent = problems.length === 0
      ? 'selftest: ok, ' + images.length + ' figures shown, ' + sorted + ' tables sorted'
      : 'selftest: failed: ' + problems.join('; ');
  document.body.appendChild(result);
}
if (location.hash === '#selftest') {
  if (document.readyState === 'complete') selfTest(); else window.addEventListener('load', selfTest);
}
)JS";

constexpr const char* style = R"CSS(
body { font-family: sans-serif; max-width: 70em; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; }
th { background: #f2f2f2; cursor: pointer; }
th:hover { background: #e2e2e2; }
figure { margin: 1em 0; }
img { max-width: 100%; }
figcaption { font-size: 0.9em; color: #444; }
code { background: #f6f6f6; padding: 0 0.2em; }
)CSS";

}  // namespace

std::string html_report(const std::string& markdown, const fs::path& folder) {
  std::vector<std::string> lines;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  std::ostringstream body;
  std::string title = "moshape report";
  std::string paragraph;
  const auto flush = [&] {
    if (!trim(paragraph).empty()) body << "<p>" << paragraph << "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (trim(line).empty()) {
      flush();
    } else if (line.rfind("#", 0) == 0) {
      flush();
      const std::size_t level = line.find_first_not_of('#');
      const std::string text = trim(line.substr(level));
      if (level == 1) title = text;
      body << "<h" << level << ">" << inline_html(text) << "</h" << level << ">\n";
    } else if (line.rfind("![", 0) == 0 && line.find("](") != std::string::npos) {
      flush();
      std::string caption;
      std::size_t next = i + 1;
      while (next < lines.size() && trim(lines[next]).empty())
        ++next;
      if (next < lines.size() && lines[next].size() > 2 && lines[next].front() == '*' &&
          lines[next].back() == '*') {
        caption = lines[next].substr(1, lines[next].size() - 2);
        i = next;
      }
      body << figure_html(trim(line), folder, caption);
    } else if (line.rfind("|", 0) == 0) {
      flush();
      body << "<table class=\"sortable\"><thead><tr>";
      for (const std::string& cell : table_cells(line))
        body << "<th>" << inline_html(cell) << "</th>";
      body << "</tr></thead><tbody>\n";
      if (i + 1 < lines.size() && lines[i + 1].rfind("|-", 0) == 0) ++i;
      while (i + 1 < lines.size() && lines[i + 1].rfind("|", 0) == 0) {
        body << "<tr>";
        for (const std::string& cell : table_cells(lines[++i]))
          body << "<td>" << inline_html(cell) << "</td>";
        body << "</tr>\n";
      }
      body << "</tbody></table>\n";
    } else if (line.rfind("- ", 0) == 0) {
      flush();
      body << "<ul>\n";
      for (--i; i + 1 < lines.size() && lines[i + 1].rfind("- ", 0) == 0;)
        body << "<li>" << inline_html(lines[++i].substr(2)) << "</li>\n";
      body << "</ul>\n";
    } else {
      const bool breaks = line.size() >= 2 && line.substr(line.size() - 2) == "  ";
      paragraph +=
          (paragraph.empty() ? "" : " ") + inline_html(trim(line)) + (breaks ? "<br>" : "");
    }
  }
  flush();
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         escape(title) + "</title>\n<style>" + style + "</style>\n</head>\n<body>\n" + body.str() +
         "<script>" + script + "</script>\n</body>\n</html>\n";
}

}  // namespace moshape::detail
