#include "data_files.hpp"

#include <wns/gnss/rinex_obs.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

namespace wns::gnss {
namespace {

using test::file_text;
using test::real_data;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count && i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

ObsFile parse_text(const std::string& text) {
  std::istringstream in(text);
  return parse_rinex_obs(in, "test.obs");
}

void expect_same_epochs(const ObsFile& a, const ObsFile& b, std::size_t n) {
  ASSERT_GE(a.epochs.size(), n);
  ASSERT_GE(b.epochs.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(a.epochs[i].time.tow_s, b.epochs[i].time.tow_s);
    ASSERT_EQ(a.epochs[i].satellites.size(), b.epochs[i].satellites.size()) << "epoch " << i;
    for (std::size_t s = 0; s < a.epochs[i].satellites.size(); ++s) {
      EXPECT_EQ(a.epochs[i].satellites[s].values.size(), b.epochs[i].satellites[s].values.size());
    }
  }
}

}  // namespace

// Values read off the file text: first epoch 2005-04-02 00:00:00, G03 first.
TEST(RinexObs2, GeonetFileDecodesToItsKnownValues) {
  const ObsFile f = read_rinex_obs(real_data(test::kGeonetObs));
  EXPECT_TRUE(f.errors.empty());
  EXPECT_DOUBLE_EQ(f.header.version, 2.10);
  EXPECT_EQ(f.header.marker_name, "0759");
  ASSERT_TRUE(f.header.has_approx_position);
  EXPECT_DOUBLE_EQ(f.header.approx_position_ecef_m.x(), -3976219.5082);
  EXPECT_DOUBLE_EQ(f.header.approx_position_ecef_m.z(), 3652512.9849);
  EXPECT_EQ(f.header.obs_types.at('G'), (std::vector<std::string>{"L1", "C1", "L2", "P2"}));
  ASSERT_EQ(f.epochs.size(), 120u);
  const ObsEpoch& e0 = f.epochs.front();
  EXPECT_EQ(e0.time.week, 1316);
  EXPECT_DOUBLE_EQ(e0.time.tow_s, 518400.0);
  ASSERT_EQ(e0.satellites.size(), 8u);
  const ObsSatellite& g03 = e0.satellites.front();
  EXPECT_EQ(g03.system, 'G');
  EXPECT_EQ(g03.prn, 3);
  ASSERT_NE(g03.find("C1"), nullptr);
  EXPECT_DOUBLE_EQ(g03.find("C1")->value, 24767686.375);
  EXPECT_DOUBLE_EQ(g03.find("P2")->value, 24767684.822);
  EXPECT_EQ(g03.find("L2")->lli, 4);  // under anti-spoofing
  EXPECT_EQ(e0.satellites.back().prn, 28);
  EXPECT_DOUBLE_EQ(e0.satellites.back().find("C1")->value, 21543408.487);
  EXPECT_NEAR(f.epochs.back().time.tow_s, 518400.0 + 3570.005, 1e-9);  // "00 59 30.0050000"
}

// The GEONET file has three flag-4 event records (header information: a comment) mid-file.
TEST(RinexObs2, MidFileEventRecordsAreReturnedWithTheirComments) {
  const ObsFile f = read_rinex_obs(real_data(test::kGeonetObs));
  ASSERT_EQ(f.events.size(), 3u);
  EXPECT_EQ(f.events[0].flag, 4);
  EXPECT_EQ(f.events[0].line, 855);
  ASSERT_EQ(f.events[0].records.size(), 1u);
  EXPECT_NE(f.events[0].records[0].find("RINEX FILE SPLICE"), std::string::npos);
}

TEST(RinexObs3, NagoyaFileDecodesCodeDopplerAndCn0PerSignal) {
  const ObsFile f = read_rinex_obs(real_data(test::kNagoyaObs));
  EXPECT_TRUE(f.errors.empty());
  EXPECT_DOUBLE_EQ(f.header.version, 3.04);
  EXPECT_EQ(f.header.file_system, 'M');
  EXPECT_EQ(f.header.signal_strength_unit, "DBHZ");
  EXPECT_EQ(f.header.obs_types.at('G').size(), 17u);
  EXPECT_EQ(f.header.obs_types.at('E').size(), 13u);
  ASSERT_EQ(f.epochs.size(), 301u);
  const ObsEpoch& e0 = f.epochs.front();
  EXPECT_EQ(e0.time.week, 2320);
  EXPECT_DOUBLE_EQ(e0.time.tow_s, 116400.0);
  ASSERT_EQ(e0.satellites.size(), 57u);
  const ObsSatellite& c01 = e0.satellites.front();
  EXPECT_EQ(c01.system, 'C');
  EXPECT_EQ(c01.prn, 1);
  EXPECT_DOUBLE_EQ(c01.find("C2I")->value, 36842422.530);
  EXPECT_EQ(c01.find("C2I")->ssi, 7);
  EXPECT_DOUBLE_EQ(c01.find("D2I")->value, 161.587);
  EXPECT_DOUBLE_EQ(c01.find("S2I")->value, 44.438);
  // C23 has no B1I/B3I ... C7I fields: blanks are missing values, not zeros.
  const ObsSatellite* c23 = nullptr;
  for (const ObsSatellite& s : e0.satellites) {
    if (s.system == 'C' && s.prn == 23) c23 = &s;
  }
  ASSERT_NE(c23, nullptr);
  EXPECT_EQ(c23->find("C7I"), nullptr);
  EXPECT_DOUBLE_EQ(c23->find("C6I")->value, 24656796.061);
}

TEST(RinexObs2, TruncationInsideAnEpochKeepsEveryEpochBeforeIt) {
  const std::string text = file_text(real_data(test::kGeonetObs));
  const ObsFile full = parse_text(text);
  const std::vector<std::string> lines = split_lines(text);
  const long cut_epoch_line = full.epochs[50].line;  // keep its epoch line and three observation lines
  const ObsFile cut = parse_text(join_lines(lines, static_cast<std::size_t>(cut_epoch_line + 3)));
  EXPECT_EQ(cut.epochs.size(), 50u);
  expect_same_epochs(cut, full, 50);
  ASSERT_EQ(cut.errors.size(), 1u);
  EXPECT_EQ(cut.errors[0].file, "test.obs");
  EXPECT_EQ(cut.errors[0].line, cut_epoch_line);
  EXPECT_NE(cut.errors[0].message.find("epoch dropped"), std::string::npos);
}

TEST(RinexObs2, ANonNumericValueIsReportedAndOnlyThatValueDropped) {
  std::vector<std::string> lines = split_lines(file_text(real_data(test::kGeonetObs)));
  ASSERT_NE(lines[18].find("24767686.375"), std::string::npos);
  lines[18].replace(lines[18].find("24767686.375"), 12, "2476x686.375");
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].line, 19);
  EXPECT_NE(f.errors[0].message.find("C1 of G3"), std::string::npos);
  ASSERT_EQ(f.epochs.size(), 120u);
  const ObsSatellite& g03 = f.epochs[0].satellites[0];
  EXPECT_EQ(g03.find("C1"), nullptr);
  EXPECT_NE(g03.find("L1"), nullptr);
  EXPECT_EQ(f.epochs[0].satellites[1].values.size(), 4u);
}

// Found by fuzz_rinex_obs: "nan" parsed as a value and went on to positioning.
TEST(RinexObs2, ANanValueIsRejectedLikeAnyNonNumber) {
  std::vector<std::string> lines = split_lines(file_text(real_data(test::kGeonetObs)));
  lines[18].replace(lines[18].find("24767686.375"), 12, "         nan");
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].line, 19);
  EXPECT_NE(f.errors[0].message.find("C1 of G3 is not a number"), std::string::npos);
  ASSERT_EQ(f.epochs.size(), 120u);
  EXPECT_EQ(f.epochs[0].satellites[0].find("C1"), nullptr);
  EXPECT_NE(f.epochs[0].satellites[0].find("L1"), nullptr);
}

TEST(RinexObs2, ADamagedEpochRecordLosesOnlyThatEpoch) {
  const std::string text = file_text(real_data(test::kGeonetObs));
  const ObsFile full = parse_text(text);
  std::vector<std::string> lines = split_lines(text);
  const long l = full.epochs[10].line;
  lines[static_cast<std::size_t>(l - 1)].replace(4, 2, "13");  // month 13
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  EXPECT_EQ(f.epochs.size(), 119u);
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].line, l);
  expect_same_epochs(f, full, 10);
  EXPECT_EQ(f.epochs[10].time.tow_s, full.epochs[11].time.tow_s);
}

TEST(RinexObs2, CommentLinesBetweenEpochsAreKeptAsComments) {
  std::vector<std::string> lines = split_lines(file_text(real_data(test::kGeonetObs)));
  const ObsFile full = parse_text(join_lines(lines, lines.size()));
  const std::size_t at = static_cast<std::size_t>(full.epochs[5].line - 1);
  lines.insert(lines.begin() + static_cast<long>(at),
               "operator note: antenna checked                              COMMENT");
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  EXPECT_TRUE(f.errors.empty());
  EXPECT_EQ(f.epochs.size(), 120u);
  ASSERT_EQ(f.comments_in_body.size(), 1u);
  EXPECT_EQ(f.comments_in_body[0], "operator note: antenna checked");
}

TEST(RinexObs3, AMissingSatelliteLineDropsItsEpochAndKeepsTheNext) {
  const std::string text = file_text(real_data(test::kNagoyaObs));
  const ObsFile full = parse_text(text);
  std::vector<std::string> lines = split_lines(text);
  const long l = full.epochs[100].line;
  lines.erase(lines.begin() + l + 4);  // one satellite line of epoch 100
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  EXPECT_EQ(f.epochs.size(), 300u);
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].line, l);
  expect_same_epochs(f, full, 100);
  EXPECT_EQ(f.epochs[100].time.tow_s, full.epochs[101].time.tow_s);
}

TEST(RinexObs3, TruncationKeepsEveryCompleteEpoch) {
  const std::string text = file_text(real_data(test::kNagoyaObs));
  const ObsFile full = parse_text(text);
  const std::string cut_text = text.substr(0, text.size() / 2);
  const ObsFile cut = parse_text(cut_text);
  ASSERT_FALSE(cut.epochs.empty());
  ASSERT_EQ(cut.errors.size(), 1u);
  // Every epoch whose record ends before the cut is there.
  std::size_t complete = 0;
  const long lines_in_cut = static_cast<long>(split_lines(cut_text).size());
  for (const ObsEpoch& e : full.epochs) {
    if (e.line + static_cast<long>(e.satellites.size()) <= lines_in_cut - 1) ++complete;
  }
  EXPECT_EQ(cut.epochs.size(), complete);
  expect_same_epochs(cut, full, cut.epochs.size());
}

TEST(RinexObs3, EventRecordsAreReturnedAndDoNotBecomeEpochs) {
  std::vector<std::string> lines = split_lines(file_text(real_data(test::kNagoyaObs)));
  const ObsFile full = parse_text(join_lines(lines, lines.size()));
  const std::size_t at = static_cast<std::size_t>(full.epochs[1].line - 1);
  const std::vector<std::string> inserted = {"> 2024 06 24 08 20  0.5000000  5  0",
                                             ">                              4  1",
                                             "power cycle of the recorder                                 COMMENT"};
  lines.insert(lines.begin() + static_cast<long>(at), inserted.begin(), inserted.end());
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  EXPECT_TRUE(f.errors.empty());
  EXPECT_EQ(f.epochs.size(), 301u);
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[0].flag, 5);
  EXPECT_TRUE(f.events[0].has_time);
  EXPECT_DOUBLE_EQ(f.events[0].time.tow_s, 116400.5);
  EXPECT_EQ(f.events[1].flag, 4);
  EXPECT_FALSE(f.events[1].has_time);
  ASSERT_EQ(f.events[1].records.size(), 1u);
}

TEST(RinexObs, AFileThatIsNotRinexGivesOneClearError) {
  const ObsFile f = parse_text("hello\nworld\n");
  EXPECT_TRUE(f.epochs.empty());
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].line, 1);
  EXPECT_NE(f.errors[0].message.find("not a RINEX file"), std::string::npos);
  const ObsFile missing = read_rinex_obs("/nonexistent/file.obs");
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].message, "cannot open file");
}

namespace {

TEST(RinexObs3, StreamedEpochsAreTheEpochsOfTheWholeFileRead) {
  const std::string path = real_data("rinex-nagoya-static-2024/rover.obs");
  const ObsFile whole = read_rinex_obs(path);
  std::vector<ObsEpoch> streamed;
  int header_seen_with_types = 0;
  const ObsFile rest = stream_rinex_obs(path, [&](const ObsHeader& h, ObsEpoch&& e) {
    if (!h.obs_types.empty()) ++header_seen_with_types;
    streamed.push_back(std::move(e));
  });
  EXPECT_TRUE(rest.epochs.empty());
  ASSERT_EQ(streamed.size(), whole.epochs.size());
  EXPECT_EQ(header_seen_with_types, static_cast<int>(streamed.size()));
  for (std::size_t i = 0; i < streamed.size(); ++i) {
    ASSERT_EQ(streamed[i].satellites.size(), whole.epochs[i].satellites.size()) << "epoch " << i;
    EXPECT_EQ(streamed[i].time.tow_s, whole.epochs[i].time.tow_s);
    const ObsSatellite& a = streamed[i].satellites.back();
    const ObsSatellite& b = whole.epochs[i].satellites.back();
    ASSERT_EQ(a.values.size(), b.values.size());
    for (std::size_t k = 0; k < a.values.size(); ++k) EXPECT_EQ(a.values[k].value, b.values[k].value);
  }
  EXPECT_EQ(rest.errors.size(), whole.errors.size());
}

TEST(RinexObs3, NonFiniteAndDoublySignedValuesAreNotNumbers) {
  // One satellite line whose first value is "nan", second "+-1.5": both are
  // reported and dropped; the others are kept (including "+21.5" as 21.5).
  const std::string header = "     3.04           OBSERVATION DATA    G                   RINEX VERSION / TYPE\n"
                             "G    3 C1C S1C D1C                                          SYS / # / OBS TYPES \n"
                             "                                                            END OF HEADER\n";
  const std::string body = "> 2024 06 24 08 20  0.0000000  0  1\n"
                           "G05           nan          +-1.5           +21.5  \n";
  const ObsFile f = parse_text(header + body);
  ASSERT_EQ(f.epochs.size(), 1u);
  ASSERT_EQ(f.epochs[0].satellites.size(), 1u);
  const ObsSatellite& sat = f.epochs[0].satellites[0];
  ASSERT_EQ(sat.values.size(), 1u);
  EXPECT_EQ(sat.values[0].code, "D1C");
  EXPECT_DOUBLE_EQ(sat.values[0].value, 21.5);
  EXPECT_EQ(f.errors.size(), 2u);
}

}  // namespace
// RINEX 3.04 5.3: LLI is blank or 0-7, SSI blank or 0-9. Any other
// character is reported with its line and counted, and the value it flags
// is dropped rather than read with a guessed flag.
TEST(RinexObs3, BadLossOfLockAndSignalStrengthFlagsAreReportedCountedAndTheirValuesDropped) {
  const std::string text = file_text(real_data(test::kNagoyaObs));
  const ObsFile full = parse_text(text);
  std::vector<std::string> lines = split_lines(text);
  const long l = full.epochs[10].line;  // epoch line; the satellite lines follow
  std::string& sat_line = lines[static_cast<std::size_t>(l)];
  // First field (X1 of the first satellite) at columns 4-19: LLI column 18, SSI column 19 (1-based).
  ASSERT_GE(sat_line.size(), 35u);
  sat_line[17] = 'x';
  std::string& next_line = lines[static_cast<std::size_t>(l) + 1];
  next_line[34] = '#';  // SSI of the second field
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  EXPECT_EQ(f.counters.bad_lli, 1);
  EXPECT_EQ(f.counters.bad_ssi, 1);
  ASSERT_EQ(f.errors.size(), 2u);
  EXPECT_EQ(f.errors[0].line, l + 1);
  EXPECT_NE(f.errors[0].message.find("loss-of-lock indicator 'x'"), std::string::npos) << f.errors[0].message;
  EXPECT_EQ(f.errors[1].line, l + 2);
  EXPECT_NE(f.errors[1].message.find("signal strength indicator '#'"), std::string::npos) << f.errors[1].message;
  EXPECT_EQ(f.epochs[10].satellites[0].values.size() + 1, full.epochs[10].satellites[0].values.size());
  EXPECT_EQ(f.epochs.size(), full.epochs.size());
}

TEST(RinexObs3, AnObservationCodeThatIsNoCodeOfItsSystemIsReportedAndCounted) {
  const std::string text = file_text(real_data(test::kNagoyaObs));
  std::vector<std::string> lines = split_lines(text);
  long at = -1;
  for (std::size_t i = 0; i < lines.size() && at < 0; ++i) {
    if (lines[i].rfind("G   17", 0) == 0) at = static_cast<long>(i);
  }
  ASSERT_GE(at, 0);
  lines[static_cast<std::size_t>(at)].replace(11, 3, "C9Z");  // the second code, C1C, becomes C9Z
  const ObsFile f = parse_text(join_lines(lines, lines.size()));
  EXPECT_EQ(f.counters.unknown_codes, 1);
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].line, at + 1);
  EXPECT_NE(f.errors[0].message.find("'C9Z' is no code of system G"), std::string::npos) << f.errors[0].message;
  EXPECT_EQ(f.epochs.size(), 301u);
}

TEST(RinexObs, TheRealFilesHaveNoBadFlagsOrCodes) {
  for (const char* name : {test::kNagoyaObs, test::kGeonetObs}) {
    const ObsFile f = read_rinex_obs(real_data(name));
    EXPECT_EQ(f.counters.unknown_codes + f.counters.bad_lli + f.counters.bad_ssi, 0) << name;
  }
}

}  // namespace wns::gnss
