#pragma once
// Markdown output and number formatting shared by the studies' fragments.
#include <string>
#include <vector>

namespace bench {

// A GitHub-flavoured table; `|` inside cells is escaped.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

std::string fixed(double v, int decimals);         // "12.35"; "inf"/"nan" spelled out
std::string ms_spread(double min, double median, double max);  // "12.3 (11.9 – 13.0)"
std::string error_255(double v);                   // "0.0012 (0.31/255)"

// Writes text atomically (temporary file, then rename). Throws std::runtime_error on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace bench
