#include "dodge/evaluation/csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "dodge/physics/errors.h"
#include "test_files.h"

namespace dodge {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& file, const std::vector<std::string>& header = {}) {
  try {
    ReadNumericCsv(file, header);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Csv, ReadsCommentsHeaderAndRows) {
  testing::TempDir dir;
  const std::string f =
      dir.Write("a.csv", "# made by hand\n#\na, b ,c\n1,2.5,-3e-2\n +4 , 5,6\n\n");
  const NumericTable t = ReadNumericCsv(f, {"a", "b", "c"});
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{1, 2.5, -3e-2}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(t.row_lines, (std::vector<int>{4, 5}));
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  testing::TempDir dir;
  EXPECT_THAT(ErrorOf(dir.Write("h.csv", "a,b\n1,2\n"), {"a", "c"}),
              HasSubstr("h.csv:1: expected header 'a,c', found 'a,b'"));
  EXPECT_THAT(ErrorOf(dir.Write("n.csv", "a,b\n1,2\n3,x\n")),
              HasSubstr("n.csv:3: column 'b' (2): expected a number, found 'x'"));
  EXPECT_THAT(ErrorOf(dir.Write("nan.csv", "a,b\n1,nan\n")),
              HasSubstr("nan.csv:2: column 'b' (2): expected a finite number, found 'nan'"));
  EXPECT_THAT(ErrorOf(dir.Write("inf.csv", "a,b\n-inf,1\n")),
              HasSubstr("inf.csv:2: column 'a' (1): expected a finite number, found '-inf'"));
  EXPECT_THAT(ErrorOf(dir.Write("c.csv", "a,b\n1,2,3\n")),
              HasSubstr("c.csv:2: expected 2 columns, found 3"));
  EXPECT_THAT(ErrorOf(dir.Write("e.csv", "a,b\n1,\n")),
              HasSubstr("e.csv:2: column 'b' (2): expected a number, found ''"));
  EXPECT_THAT(ErrorOf(dir.Write("t.csv", "a,b\n1,2x\n")), HasSubstr("found '2x'"));
  EXPECT_THAT(ErrorOf(dir.Write("gap.csv", "a\n1\n\n2\n")),
              HasSubstr("gap.csv:3: empty line in the middle of the table"));
  EXPECT_THAT(ErrorOf(dir.Write("empty.csv", "")), HasSubstr("empty file"));
  EXPECT_THAT(ErrorOf(dir.File("missing.csv")), HasSubstr("missing.csv: cannot open file"));
}

TEST(Csv, FormatDoubleRoundTripsExactly) {
  for (const double x : {0.1, 1.0 / 3.0, -2.5e-300, 12.250169119999999,
                         std::numeric_limits<double>::max(), 0.0, -0.0}) {
    const std::string text = FormatDouble(x);
    EXPECT_EQ(std::stod(text), x) << text;
  }
  EXPECT_EQ(FormatDouble(0.1), "0.1");  // the shortest exact text
  EXPECT_EQ(FormatDouble(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatDouble(2.0), "2");
}

TEST(AtomicFileWriter, LeavesNothingBehindWithoutCommit) {
  testing::TempDir dir;
  const std::string path = dir.File("out.csv");
  {
    AtomicFileWriter w(path);
    w.stream() << "half a file";
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  {
    AtomicFileWriter w(path);
    w.stream() << "done\n";
    w.Commit();
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST(AtomicFileWriter, UnwritableDirectoryIsAnInputError) {
  EXPECT_THROW(AtomicFileWriter("/nonexistent-dir/out.csv"), InputError);
}

}  // namespace
}  // namespace dodge
