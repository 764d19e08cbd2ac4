#include <gtest/gtest.h>

#include "flail/doe/csv.hpp"
#include "flail/doe/error.hpp"
#include "test_support.hpp"

namespace flail::doe {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

TEST(Csv, ReadsPaperTable2) {
  const auto t = read_csv(test::paper_dir() + "/table2-bounce-restitution.csv");
  ASSERT_EQ(t.header.size(), 2U);
  EXPECT_EQ(t.header[0], "x1_restitution_glume_steel");
  const auto y = t.numeric_column("y1_bounce_height_mm");
  ASSERT_EQ(y.size(), 5U);
  EXPECT_DOUBLE_EQ(y[0], 18.22);
  EXPECT_DOUBLE_EQ(y[4], 37.57);
  EXPECT_EQ(t.line[0], 2U);
}

TEST(Csv, QuotesCrlfBlankLinesAndSigns) {
  const auto t = parse_csv("name,\"a, b\"\r\n\"x \"\"q\"\"\", +1.5e1\r\n\r\n  y , -2 \r\n", "mem.csv");
  ASSERT_EQ(t.header.size(), 2U);
  EXPECT_EQ(t.header[1], "a, b");
  ASSERT_EQ(t.rows.size(), 2U);
  EXPECT_EQ(t.rows[0][0], "x \"q\"");
  EXPECT_EQ(t.rows[1][0], "y");
  EXPECT_EQ(t.line[1], 4U);  // the blank line 3 is skipped but counted
  const auto v = t.numeric_column("a, b");
  EXPECT_DOUBLE_EQ(v[0], 15.0);
  EXPECT_DOUBLE_EQ(v[1], -2.0);
}

TEST(Csv, NonNumericCellNamesFileRowColumn) {
  const auto t = parse_csv("x,y\n1,2\n3,abc\n", "data.csv");
  const auto msg = message_of([&] { (void)t.numeric_column("y"); });
  EXPECT_NE(msg.find("data.csv:3:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'abc' is not a number"), std::string::npos) << msg;
}

TEST(Csv, EmptyCellAndTrailingGarbageRejected) {
  const auto t = parse_csv("x,y\n1,\n2,3.0kg\n", "d.csv");
  EXPECT_NE(message_of([&] { (void)t.numeric_column("y"); }).find("d.csv:2:2 (column 'y'): empty cell"), std::string::npos);
  double v = 0;
  EXPECT_FALSE(parse_number("3.0kg", v));
  EXPECT_FALSE(parse_number("nan", v));
  EXPECT_FALSE(parse_number("1e999", v));
  EXPECT_TRUE(parse_number(" 0.25 ", v));
  EXPECT_DOUBLE_EQ(v, 0.25);
}

TEST(Csv, MissingColumnListsAvailableOnes) {
  const auto t = parse_csv("x,y\n1,2\n", "d.csv");
  const auto msg = message_of([&] { (void)t.column_index("z"); });
  EXPECT_NE(msg.find("d.csv:1: no column named 'z' (columns: x, y)"), std::string::npos) << msg;
}

TEST(Csv, RaggedRowAndUnclosedQuoteAndMissingFile) {
  EXPECT_NE(message_of([] { (void)parse_csv("x,y\n1,2\n3\n", "r.csv"); }).find("r.csv:3:2"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_csv("x,y\n\"1,2\n", "q.csv"); }).find("q.csv:2:1"), std::string::npos);
  EXPECT_NE(message_of([] { (void)read_csv("/nonexistent/f.csv"); }).find("/nonexistent/f.csv: cannot open"), std::string::npos);
  EXPECT_NE(message_of([] { (void)parse_csv("", "e.csv"); }).find("e.csv: no header"), std::string::npos);
}

}  // namespace
}  // namespace flail::doe
