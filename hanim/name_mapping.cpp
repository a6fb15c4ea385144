#include "hanim/name_mapping.h"

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

#include "hanim/standard_names.h"

namespace hanim {
namespace {

// ---- The course skeleton's French names (seed-summary.md §1). Extend here. ----
struct CourseName {
  std::string_view word;                       // folded (foldCourseName) base word
  int number;                                  // 0 = not numbered; else VERTEBRE n
  std::string_view left;                       // joint for G. (or the joint when unsided)
  std::string_view right;                      // joint for D.; empty when unsided
  std::string_view relatedLeft, relatedRight;  // CourseNonStandard: joint at the same centre
};

constexpr std::array kCourseNames = {
    CourseName{"vertebre", 1, "vl5", "", "", ""},
    CourseName{"vertebre", 2, "vl1", "", "", ""},
    CourseName{"vertebre", 3, "vt10", "", "", ""},
    CourseName{"vertebre", 4, "vt1", "", "", ""},
    CourseName{"vertebre", 5, "vc4", "", "", ""},
    CourseName{"racine", 0, "humanoid_root", "", "", ""},
    CourseName{"clavicule", 0, "l_sternoclavicular", "r_sternoclavicular", "", ""},
    CourseName{"epaule", 0, "l_shoulder", "r_shoulder", "", ""},
    CourseName{"coude", 0, "l_elbow", "r_elbow", "", ""},
    CourseName{"poignet", 0, "l_radiocarpal", "r_radiocarpal", "", ""},
    CourseName{"hanche", 0, "l_hip", "r_hip", "", ""},
    CourseName{"cuisse", 0, "", "", "l_hip", "r_hip"},
    CourseName{"genou", 0, "l_knee", "r_knee", "", ""},
    CourseName{"cheville", 0, "l_talocrural", "r_talocrural", "", ""},
    CourseName{"talon", 0, "l_tarsometatarsal_2", "r_tarsometatarsal_2", "", ""},
};
constexpr std::array<std::string_view, 4> kLeftWords = {"g", "gauche", "left", "l"};
constexpr std::array<std::string_view, 5> kRightWords = {"d", "droite", "droit", "right", "r"};

// Spelling variants seen in real files that are neither standard nor X3DUOM aliases
// (l_calcaneocuboid and l_metatarsophalangeal are already aliases in the generated tables).
constexpr std::array<std::pair<std::string_view, std::string_view>, 0> kJointVariants{};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

struct Entry {
  std::string_view standard;
  NameMatchKind kind;  // Standard or Alias, before case folding
};
using Table = std::unordered_map<std::string, Entry>;

void put(Table& t, std::string_view key, std::string_view standard, NameMatchKind kind) {
  t.emplace(lower(key), Entry{standard, kind});  // first writer wins: standard names go first
}

const Table& jointTable() {
  static const Table t = [] {
    Table m;
    for (const StandardJoint& j : standardJoints()) put(m, j.name, j.name, NameMatchKind::Standard);
    for (const StandardJoint& j : standardJoints())
      for (std::string_view a : j.aliases) put(m, a, j.name, NameMatchKind::Alias);
    for (const LegacyJointName& l : legacyJointNames())
      put(m, l.legacy, standardJoints()[l.joint].name, NameMatchKind::Alias);
    for (const auto& [variant, standard] : kJointVariants)
      put(m, variant, standard, NameMatchKind::Alias);
    return m;
  }();
  return t;
}

const Table& segmentTable() {
  static const Table t = [] {
    Table m;
    for (const StandardSegment& s : standardSegments())
      put(m, s.name, s.name, NameMatchKind::Standard);
    for (const StandardSegment& s : standardSegments())
      for (std::string_view a : s.aliases) put(m, a, s.name, NameMatchKind::Alias);
    return m;
  }();
  return t;
}

const Table& featurePointTable() {
  static const Table t = [] {
    Table m;
    for (const StandardFeaturePoint& p : standardFeaturePoints())
      put(m, p.name, p.name, NameMatchKind::Standard);
    for (const StandardFeaturePoint& p : standardFeaturePoints())
      for (std::string_view a : p.aliases) put(m, a, p.name, NameMatchKind::Alias);
    return m;
  }();
  return t;
}

NameMatch lookup(const Table& t, std::string_view name) {
  auto it = t.find(lower(name));
  if (it == t.end()) return {};
  const Entry& e = it->second;
  bool sameCase = e.kind == NameMatchKind::Standard ? name == e.standard : true;
  if (e.kind == NameMatchKind::Standard)
    return {e.standard, sameCase ? NameMatchKind::Standard : NameMatchKind::CaseVariant, {}};
  return {e.standard, NameMatchKind::Alias, {}};
}

template <std::size_t N>
bool isOneOf(std::string_view w, const std::array<std::string_view, N>& words) {
  for (std::string_view x : words)
    if (w == x) return true;
  return false;
}

NameMatch matchCourse(std::string_view name) {
  std::string folded = foldCourseName(name);
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < folded.size();) {
    std::size_t j = folded.find(' ', i);
    if (j == std::string::npos) j = folded.size();
    tokens.emplace_back(folded.substr(i, j - i));
    i = j + 1;
  }
  if (tokens.empty() || tokens.size() > 3) return {};
  std::string word;
  int number = 0, side = 0;  // side: 0 none, 1 left, 2 right
  for (const std::string& tok : tokens) {
    if (tok[0] >= '0' && tok[0] <= '9') {
      if (number != 0 || tok.size() > 2) return {};
      number = std::stoi(tok);
    } else if (!word.empty() && side == 0 && isOneOf(tok, kLeftWords)) {
      side = 1;
    } else if (!word.empty() && side == 0 && isOneOf(tok, kRightWords)) {
      side = 2;
    } else if (word.empty()) {
      word = tok;
    } else {
      return {};
    }
  }
  for (const CourseName& c : kCourseNames) {
    if (c.word != word || c.number != number) continue;
    bool sided = !c.right.empty() || !c.relatedRight.empty();
    if (sided != (side != 0)) return {};
    if (c.left.empty())
      return {{}, NameMatchKind::CourseNonStandard, side == 2 ? c.relatedRight : c.relatedLeft};
    return {side == 2 ? c.right : c.left, NameMatchKind::Course, {}};
  }
  return {};
}

// `prefix_rest` where rest is a known name; the prefix is not a side marker (l_, r_).
template <typename Match>
NameMatch stripPrefix(std::string_view name, Match&& match) {
  for (std::size_t pos = name.find('_'); pos != std::string_view::npos;
       pos = name.find('_', pos + 1)) {
    std::string_view prefix = name.substr(0, pos);
    std::string_view rest = name.substr(pos + 1);
    if (prefix.empty() || rest.empty()) continue;
    std::string lp = lower(prefix);
    if (lp == "l" || lp == "r") continue;
    NameMatch m = match(rest);
    if (m.kind != NameMatchKind::None) {
      if (m.kind != NameMatchKind::CourseNonStandard) m.kind = NameMatchKind::Prefixed;
      return m;
    }
  }
  return {};
}

NameMatch matchJointUnprefixed(std::string_view name) {
  NameMatch m = lookup(jointTable(), name);
  if (m.found()) return m;
  return matchCourse(name);
}

}  // namespace

std::string foldCourseName(std::string_view s) {
  std::string out;
  auto emit = [&out](char c) {
    bool digit = c >= '0' && c <= '9';
    if (c == ' ') {
      if (!out.empty() && out.back() != ' ') out += ' ';
      return;
    }
    if (!out.empty() && out.back() != ' ') {
      char b = out.back();
      bool prevDigit = b >= '0' && b <= '9';
      if (prevDigit != digit) out += ' ';
    }
    out += c;
  };
  // Base letter of the accented Latin-1 range U+00C0..U+00FF (as lower case), 0 = drop.
  static constexpr char kLatin1[] =
      "aaaaaaaceeeeiiiidnooooo\0ouuuuyts"   // U+00C0..U+00DF
      "aaaaaaaceeeeiiiidnooooo\0ouuuuyty";  // U+00E0..U+00FF
  for (std::size_t i = 0; i < s.size(); ++i) {
    auto c = static_cast<unsigned char>(s[i]);
    unsigned code = 0;
    if (c == 0xC3 && i + 1 < s.size()) {  // UTF-8 two-byte U+00C0..U+00FF
      code = 0xC0 + (static_cast<unsigned char>(s[i + 1]) & 0x3F);
      ++i;
    } else if (c >= 0xC0) {  // Latin-1 byte
      code = c;
    }
    if (code >= 0xC0 && code <= 0xFF) {
      char base = kLatin1[code - 0xC0];
      if (base) emit(base);
    } else if (c == '.' || c == '_' || c == '-' || c == ' ' || c == '\t') {
      emit(' ');
    } else if (c >= 'A' && c <= 'Z') {
      emit(static_cast<char>(c - 'A' + 'a'));
    } else if (c < 0x80) {
      emit(static_cast<char>(c));
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

NameMatch matchJointName(std::string_view name) {
  NameMatch m = matchJointUnprefixed(name);
  if (m.kind != NameMatchKind::None) return m;
  return stripPrefix(name, matchJointUnprefixed);
}

NameMatch matchSegmentName(std::string_view name) {
  auto direct = [](std::string_view n) { return lookup(segmentTable(), n); };
  NameMatch m = direct(name);
  if (m.found()) return m;
  return stripPrefix(name, direct);
}

std::string_view standardJointName(std::string_view name) { return matchJointName(name).standard; }

std::string_view standardSegmentName(std::string_view name) {
  return matchSegmentName(name).standard;
}

std::string standardSiteName(std::string_view name) {
  auto site = [](std::string_view n) -> std::string {
    for (std::string_view suffix : {"_tip", "_view", "_pt"}) {
      if (n.size() > suffix.size() && lower(n.substr(n.size() - suffix.size())) == suffix) {
        NameMatch m = lookup(featurePointTable(), n.substr(0, n.size() - suffix.size()));
        if (m.found()) return std::string(m.standard) + std::string(suffix);
      }
    }
    NameMatch m = lookup(featurePointTable(), n);
    return m.found() ? std::string(m.standard) : std::string();
  };
  std::string s = site(name);
  for (std::size_t pos = name.find('_'); s.empty() && pos != std::string_view::npos;
       pos = name.find('_', pos + 1)) {
    std::string lp = lower(name.substr(0, pos));
    if (pos == 0 || lp == "l" || lp == "r") continue;
    s = site(name.substr(pos + 1));
  }
  return s;
}

}  // namespace hanim
