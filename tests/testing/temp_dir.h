#ifndef SCANFORGE_TESTS_TESTING_TEMP_DIR_H_
#define SCANFORGE_TESTS_TESTING_TEMP_DIR_H_

#include <string>

#include "common/util/scoped_directory.h"

namespace scanforge {

// A fresh directory, removed with everything in it when the test ends.
class TempDir {
 public:
  TempDir() : dir_(*ScopedDirectory::CreateTemporary("scanforge-test-")) {}
  const std::string& path() const { return dir_.path(); }

 private:
  ScopedDirectory dir_;
};

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_TESTING_TEMP_DIR_H_
