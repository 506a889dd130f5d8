#include <moshape/core/point_set.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <moshape/core/errors.hpp>

namespace moshape {
namespace {

using ::testing::HasSubstr;

std::vector<PointSet> read(const std::string& text) {
  std::istringstream in(text);
  return read_point_sets(in, "front.txt");
}

TEST(PointSet, ReadsSetsSeparatedByBlankLinesAndSkipsComments) {
  const auto sets = read("# header\n1 2\n3 4  # trailing\n\n\n5\t6\n# only a comment\n7 8\n");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].points.rows(), 2);
  EXPECT_EQ(sets[0].points(1, 1), 4.0);
  EXPECT_EQ(sets[0].first_line, 2u);
  EXPECT_EQ(sets[1].points.rows(), 2);
  EXPECT_EQ(sets[1].points(1, 0), 7.0);
  EXPECT_EQ(sets[1].first_line, 6u);
}

TEST(PointSet, AcceptsSignsExponentsAndWindowsLineEnds) {
  const auto sets = read("+1.5e-3 -2E2\r\n.5 4.\r\n");
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_DOUBLE_EQ(sets[0].points(0, 0), 1.5e-3);
  EXPECT_DOUBLE_EQ(sets[0].points(0, 1), -200.0);
  EXPECT_DOUBLE_EQ(sets[0].points(1, 0), 0.5);
}

TEST(PointSet, EmptyInputHasNoSets) {
  EXPECT_TRUE(read("\n# nothing\n\n").empty());
}

TEST(PointSet, NonNumberNamesFileLineAndToken) {
  try {
    read("1 2\n3 x4\n");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.line(), 2u);
    EXPECT_THAT(error.what(), HasSubstr("front.txt:2:"));
    EXPECT_THAT(error.what(), HasSubstr("'x4' is not a number"));
  }
}

TEST(PointSet, WrongDimensionNamesLineAndBothSizes) {
  try {
    read("1 2\n\n3 4 5\n");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& error) {
    EXPECT_THAT(error.what(), HasSubstr("front.txt:3: point has 3 values, expected 2"));
  }
}

TEST(PointSet, WriteThenReadRoundTripsExactly) {
  ObjectiveMatrix a(2, 3);
  a << 0.1, 1.0 / 3.0, -2.5e-300, 1e300, 7.0, 0.0;
  ObjectiveMatrix b(1, 3);
  b << 1.0, 2.0, 3.0;
  std::ostringstream out;
  write_point_sets(out, {a, b});
  const auto sets = read(out.str());
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].points, a);
  EXPECT_EQ(sets[1].points, b);
}

// The reader takes its input 64 KiB at a time: lines cut by a chunk's end, a line longer than
// a chunk, and a last line with no newline read as they would in one piece.
TEST(PointSet, LinesAcrossTheReadersChunksAndALastLineWithoutNewlineReadWhole) {
  std::string text;
  std::vector<double> expected;
  for (int i = 0; text.size() < 200000; ++i) {
    const double x = 0.001 * i + 1.0 / 3.0;
    expected.push_back(x);
    std::ostringstream row;
    row.precision(17);
    row << x << ' ' << -x << (i % 7 == 0 ? "   # a comment\n" : "\n");
    text += row.str();
  }
  const std::string long_comment(70000, 'c');  // longer than a chunk
  text += "# " + long_comment + "\n\n5 6\n7 " + std::string(70000, ' ') + "8";
  const auto sets = read(text);
  ASSERT_EQ(sets.size(), 2u);
  ASSERT_EQ(sets[0].points.rows(), static_cast<Eigen::Index>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(sets[0].points(static_cast<Eigen::Index>(i), 0), expected[i]) << "row " << i;
    ASSERT_EQ(sets[0].points(static_cast<Eigen::Index>(i), 1), -expected[i]) << "row " << i;
  }
  EXPECT_EQ(sets[1].points, (ObjectiveMatrix(2, 2) << 5, 6, 7, 8).finished());
  EXPECT_EQ(sets[1].first_line, expected.size() + 3);
  try {
    read(text + "\n9 z\n");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.line(), expected.size() + 5);
    EXPECT_THAT(error.what(), HasSubstr("'z' is not a number"));
  }
}

TEST(PointSet, ParsePointAcceptsSpacesAndCommas) {
  const Vector p = parse_point("1.1, 2  -3", "--reference");
  ASSERT_EQ(p.size(), 3);
  EXPECT_EQ(p[2], -3.0);
}

TEST(PointSet, ParsePointErrorsNameTheOption) {
  EXPECT_THAT([] { parse_point("1 a", "--reference"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "--reference = '1 a' is invalid; expected numbers separated by blanks or commas "
                  "('a' is not a number)"));
  EXPECT_THAT([] { parse_point("  ", "--reference"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "--reference = '  ' is invalid; expected numbers separated by blanks or commas"));
}

TEST(PointSet, MissingFileIsAnErrorNamingIt) {
  EXPECT_THAT([] { read_point_sets_file("/nonexistent/front.txt"); },
              testing::ThrowsMessage<InvalidArgument>(
                  "/nonexistent/front.txt: cannot open file for reading"));
}

}  // namespace
}  // namespace moshape
