// common/: the YAML reader's repeated keys, input files that are folders, SHA-256, excerpts.
#include <gtest/gtest.h>

#include "common/file_digest.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "common/yaml_reader.h"
#include "temp_files.h"

namespace romie {
namespace {

TEST(YamlReader, ARepeatedKeyIsAnErrorNamingBothLines) {
  testing::TempDir dir;
  const std::string top = dir.write("top.yaml", "a: 1\nb: 2\na: 3\n");
  try {
    yaml::load(top);
    ADD_FAILURE() << "a repeated key loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), top);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.message(), "a: repeats the key of line 1 (one value per key)");
  }
  // deep in a sequence of maps too, and a flow map
  const std::string nested = dir.write("nested.yaml", "list:\n  - {x: 1}\n  - y: 1\n    z: 2\n    y: 5\n");
  try {
    yaml::load(nested);
    ADD_FAILURE() << "a nested repeated key loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(e.message().find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(yaml::load(dir.write("fine.yaml", "a: {x: 1}\nb: {x: 2}\n")));  // the same key in two maps is fine
}

TEST(TextFile, AFolderOrAMissingFileIsNamed) {
  testing::TempDir dir;
  try {
    read_text_file(dir.root());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), dir.root());
    EXPECT_EQ(e.message(), "is a folder, not a file");
  }
  EXPECT_THROW(read_text_file(dir.path("nope.csv")), InputError);
  EXPECT_EQ(read_text_file(dir.write("t.txt", "x,y\n")), "x,y\n");
  EXPECT_THROW(yaml::load(dir.root()), InputError);
}

TEST(FileDigest, IsSha256) {
  // FIPS 180-2's example
  EXPECT_EQ(sha256_of("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  testing::TempDir dir;
  EXPECT_EQ(sha256_of_file(dir.write("abc", "abc")), sha256_of("abc"));
}

TEST(InputError, AnExcerptKeepsAMessageShort) {
  EXPECT_EQ(excerpt("short"), "short");
  EXPECT_EQ(excerpt(std::string(1000000, 'x')).size(), 43u);
}

}  // namespace
}  // namespace romie
