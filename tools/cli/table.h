#ifndef SCANFORGE_TOOLS_CLI_TABLE_H_
#define SCANFORGE_TOOLS_CLI_TABLE_H_

#include <string>
#include <vector>

namespace scanforge::cli {

// A plain-text table: columns as wide as their widest cell, two spaces apart, empty cells
// shown as "-", so that it reads in a terminal and splits into the same fields with awk.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : rows_{std::move(header)} {}

  void AddRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::string Render() const;

 private:
  std::vector<std::vector<std::string>> rows_;  // the header first
};

}  // namespace scanforge::cli

#endif  // SCANFORGE_TOOLS_CLI_TABLE_H_
