#include "common/cli/standard_flags.h"

namespace scanforge::cli {

void AddDataDirFlag(FlagSet& flags, std::string* data_dir) {
  flags.Group("Data");
  flags.Add("data_dir", data_dir, "Directory of the RocksDB store (also scanforge serve's).");
}

void AddInputFlag(FlagSet& flags, std::vector<std::string>* inputs) {
  flags.Add("input", inputs, "Input files, as well as or instead of positional FILE arguments.");
}

std::vector<std::string> InputFiles(const std::vector<std::string>& positional,
                                    const std::vector<std::string>& flagged) {
  std::vector<std::string> files = positional;
  files.insert(files.end(), flagged.begin(), flagged.end());
  return files;
}

}  // namespace scanforge::cli
