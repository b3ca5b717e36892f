#include "tillsim/core/csv.hpp"

#include <string>

#include <gtest/gtest.h>

namespace tillsim::core {
namespace {

// Every line and column below is counted by hand from the text of its case (1-based, bytes, lines
// as physical lines).

/// The diagnostics of reading `text` as `header` with `fields` fields, one per line.
std::string errors_of(std::string_view text, std::string_view header = "a,b", std::size_t fields = 2) {
  std::vector<Diagnostic> errors;
  (void)read_csv(text, header, fields, "f.csv", errors);
  std::string s;
  for (const auto& d : errors) s += d.str() + "\n";
  return s;
}

TEST(Csv, ALeadingUtf8BomIsDropped) {
  // Excel's "CSV UTF-8" starts the file with EF BB BF; the header after it must still match, and the
  // fields' columns count from after it ("1" at column 1, "2" at column 3 of line 2).
  std::vector<Diagnostic> errors;
  const auto t = read_csv("\xEF\xBB\xBF" "a,b\n1,2\n", "a,b", 2, "f.csv", errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].line, 2);
  EXPECT_EQ(t.rows[0].fields[0].text, "1");
  EXPECT_EQ(t.rows[0].fields[1].col, 3);
}

TEST(Csv, ABomAnywhereElseIsNotDropped) {
  // Only a leading mark is a BOM: a header with the mark in its middle is still a wrong header.
  EXPECT_EQ(errors_of("a\xEF\xBB\xBF,b\n1,2\n"), "f.csv:1:1: header must be 'a,b'\n");
}

TEST(Csv, AQuotedHeaderAndQuotedFieldsAreRead) {
  // Excel, LibreOffice and pandas (QUOTE_ALL) quote every field; the header is compared field by field.
  std::vector<Diagnostic> errors;
  const auto t = read_csv("\"opening_mm\",\"retained_g\"\n\"0\",\"12.5\"\n", "opening_mm,retained_g", 2, "f.csv", errors);
  EXPECT_EQ(errors.size(), 0u) << errors[0].str();
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.header_line, 1);
  EXPECT_EQ(t.rows[0].fields[0].text, "0");
  EXPECT_EQ(t.rows[0].fields[1].text, "12.5");
  // A field's column is that of its first byte, the opening quote: "12.5" starts at column 5.
  EXPECT_EQ(t.rows[0].fields[0].col, 1);
  EXPECT_EQ(t.rows[0].fields[1].col, 5);
}

TEST(Csv, DoubledQuotesCommasAndNewlinesInsideQuotes) {
  std::vector<Diagnostic> errors;
  const auto t = read_csv("a,b\n\"say \"\"hi\"\", Bob\",\"x\ny\"\nlast,\"\"\n", "a,b", 2, "f.csv", errors);
  ASSERT_TRUE(errors.empty()) << errors[0].str();
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].fields[0].text, "say \"hi\", Bob");
  EXPECT_EQ(t.rows[0].fields[1].text, "x\ny");
  // The record starts on line 2; its second field at column 19 of line 2 (17 bytes of the first
  // field, then the comma); the next record is on
  // line 4, because lines are physical lines (the newline inside the quotes is one).
  EXPECT_EQ(t.rows[0].line, 2);
  EXPECT_EQ(t.rows[0].fields[1].line, 2);
  EXPECT_EQ(t.rows[0].fields[1].col, 19);
  EXPECT_EQ(t.rows[1].line, 4);
  EXPECT_EQ(t.rows[1].fields[1].text, "");
  EXPECT_EQ(t.rows[1].fields[1].col, 6);
}

TEST(Csv, AFieldAfterAQuotedNewlineIsOnTheLaterLine) {
  // "p\nq" spans lines 2-3; the field after it starts at column 4 of line 3.
  std::vector<Diagnostic> errors;
  const auto t = read_csv("a,b\n\"p\nq\",7\n", "a,b", 2, "f.csv", errors);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].line, 2);
  EXPECT_EQ(t.rows[0].fields[1].line, 3);
  EXPECT_EQ(t.rows[0].fields[1].col, 4);
  EXPECT_EQ(t.rows[0].fields[1].text, "7");
}

TEST(Csv, CrlfLineEndsAreStripped) {
  std::vector<Diagnostic> errors;
  const auto t = read_csv("\"a\",b\r\n1,\"2\"\r\n3,4\r\n\r\n# note\r\n5,6", "a,b", 2, "f.csv", errors);
  ASSERT_TRUE(errors.empty()) << errors[0].str();
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].fields[1].text, "2");
  EXPECT_EQ(t.rows[1].fields[1].text, "4");
  EXPECT_EQ(t.rows[2].line, 6);
  EXPECT_EQ(t.rows[2].fields[1].text, "6");
}

TEST(Csv, CommentsAndBlankLinesAreSkippedButNotInsideQuotes) {
  std::vector<Diagnostic> errors;
  const auto t = read_csv("# before\n\na,b\n# between\n\"x\n# not a comment\",1\n\"#y\",2\n", "a,b", 2, "f.csv", errors);
  ASSERT_TRUE(errors.empty()) << errors[0].str();
  EXPECT_EQ(t.header_line, 3);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].line, 5);
  EXPECT_EQ(t.rows[0].fields[0].text, "x\n# not a comment");
  EXPECT_EQ(t.rows[1].line, 7);
  EXPECT_EQ(t.rows[1].fields[0].text, "#y");
}

TEST(Csv, AQuoteInsideAnUnquotedFieldIsKeptAsItIs) {
  // Only a quote that opens a field starts quoting (as Python's csv and pandas read it).
  std::vector<Diagnostic> errors;
  const auto t = read_csv("a,b\n5\" pipe,2\n", "a,b", 2, "f.csv", errors);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].fields[0].text, "5\" pipe");
}

TEST(Csv, AnUnterminatedQuoteIsAnErrorWhereItOpens) {
  // The quote opens at line 3, column 3; the rows before it are kept.
  std::vector<Diagnostic> errors;
  const auto t = read_csv("a,b\n1,2\n3,\"4\n5,6\n", "a,b", 2, "f.csv", errors);
  EXPECT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].str(), "f.csv:3:3: b: unterminated quoted field: no closing '\"' before the end of the file");
}

TEST(Csv, TextAfterAClosingQuoteIsAnError) {
  // "1"x: the x at column 4 of line 2; the record is left out, the next one read.
  EXPECT_EQ(errors_of("a,b\n\"1\"x,2\n3,4\n"),
            "f.csv:2:4: a: after a quoted field's closing '\"' must come ',' or the end of the line (got 'x')\n");
  std::vector<Diagnostic> errors;
  EXPECT_EQ(read_csv("a,b\n\"1\"x,2\n3,4\n", "a,b", 2, "f.csv", errors).rows.size(), 1u);
}

TEST(Csv, AWrongFieldCountIsReportedAtTheRecord) {
  EXPECT_EQ(errors_of("a,b\n1,2,3\n\"4,5\"\n"),
            "f.csv:2:1: expected 2 comma-separated fields (a,b), found 3\n"
            "f.csv:3:1: expected 2 comma-separated fields (a,b), found 1\n");
}

TEST(Csv, AByteThatIsNotUtf8IsAnErrorAtItsPosition) {
  // "Ca" then Latin-1 é (E9) at column 3 of line 2, in field a; a JSON writer would throw on it later.
  EXPECT_EQ(errors_of("a,b\nCa\xE9n,2\n"), "f.csv:2:3: a: byte 0xE9 is not UTF-8 (tillsim reads CSV files as UTF-8)\n");
  // Inside quotes, after a quoted newline: the bad byte is on line 3, column 2.
  EXPECT_EQ(errors_of("a,b\n1,\"x\ny\xFF\"\n"), "f.csv:3:2: b: byte 0xFF is not UTF-8 (tillsim reads CSV files as UTF-8)\n");
  // UTF-8 text is fine, and a comment line is never read.
  EXPECT_EQ(errors_of("# Temp\xE9rature\na,b\n\xE8\x80\x95,2\n"), "");
}

TEST(Csv, AMissingHeaderOrNoDataIsLocated) {
  EXPECT_EQ(errors_of(""), "f.csv:1:1: no header 'a,b' found: the file has no data\n");
  EXPECT_EQ(errors_of("# only a comment\n\n"), "f.csv:1:1: no header 'a,b' found: the file has no data\n");
  // The header is on line 2 (after a comment): "no data rows" points at it.
  EXPECT_EQ(errors_of("# c\na,b\n# nothing else\n"), "f.csv:2:1: no data rows after the header\n");
  // Rows that are all wrong are reported each, not as "no data rows".
  EXPECT_EQ(errors_of("a,b\n1\n"), "f.csv:2:1: expected 2 comma-separated fields (a,b), found 1\n");
}

TEST(Csv, ARowAfterALeftOutRecordSaysSo) {
  // Line 3 has three fields and is left out: the row of line 4 follows it, the row of line 2 and
  // the row of line 5 (after line 4, taken) do not.
  std::vector<Diagnostic> errors;
  const auto t = read_csv("a,b\n1,2\n3,4,5\n6,7\n8,9\n", "a,b", 2, "f.csv", errors);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_FALSE(t.rows[0].follows_rejected);
  EXPECT_TRUE(t.rows[1].follows_rejected);
  EXPECT_FALSE(t.rows[2].follows_rejected);
}

TEST(Csv, ARowLimitStopsTheReadingAtTheFirstRecordBeyondIt) {
  // Limit 2: records on lines 2 (bad: one field) and 3 count, line 4 is the first beyond; the bad
  // record on line 5 is never read, so the errors cannot grow past the limit either.
  std::vector<Diagnostic> errors;
  const auto t = read_csv("a,b\n1\n2,3\n4,5\n6\n", "a,b", 2, "f.csv", errors, {2, "two at most"});
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].line, 3);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].str(), "f.csv:2:1: expected 2 comma-separated fields (a,b), found 1");
  EXPECT_EQ(errors[1].str(), "f.csv:4:1: more than 2 data rows: two at most");
  errors.clear();
  EXPECT_EQ(read_csv("a,b\n1,2\n3,4\n", "a,b", 2, "f.csv", errors, {2, "two at most"}).rows.size(), 2u);
  EXPECT_TRUE(errors.empty());
}

TEST(Csv, ALineOfManyFieldsIsCountedNotStored) {
  // 100001 fields on one line: the count in the message is exact (the fields beyond the two
  // expected are not kept).
  std::vector<Diagnostic> errors;
  (void)read_csv("a,b\n" + std::string(100000, ',') + "\n", "a,b", 2, "f.csv", errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].str(), "f.csv:2:1: expected 2 comma-separated fields (a,b), found 100001");
}

TEST(Csv, RowsHandedOnKeepOnlyTheFieldsAskedForAndStopWhereTheReceiverSays) {
  // Fields 1 and 3 of "a,b,c" kept: b's byte 0xFF (line 2, column 3) is neither kept nor an error,
  // a quoted kept field is unquoted, and the receiver's false after the second row ends the reading.
  std::vector<Diagnostic> errors;
  std::vector<CsvRow> rows;
  const int header = read_csv_rows("# note\na,b,c\n1,\xff,\"x,y\"\n2,b,z\n3,b,w\n", "a,b,c", 3, "f.csv", errors, {},
                                   {true, false, true}, [&](CsvRow&& r) {
                                     rows.push_back(std::move(r));
                                     return rows.size() < 2;
                                   });
  EXPECT_EQ(header, 2);
  EXPECT_TRUE(errors.empty()) << errors.front().str();
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].fields.size(), 2u);
  EXPECT_EQ(rows[0].fields[0].text, "1");
  EXPECT_EQ(rows[0].fields[1].text, "x,y");
  EXPECT_EQ(rows[0].fields[1].col, 5);
  EXPECT_EQ(rows[1].line, 4);
  // A byte that is not UTF-8 in a kept field is still an error, named by its column.
  errors.clear();
  (void)read_csv_rows("a,b,c\n1,2,\xff\n", "a,b,c", 3, "f.csv", errors, {}, {true, false, true}, [](CsvRow&&) { return true; });
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].str(), "f.csv:2:5: c: byte 0xFF is not UTF-8 (tillsim reads CSV files as UTF-8)");
}

}  // namespace
}  // namespace tillsim::core
