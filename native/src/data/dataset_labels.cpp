// Label tables of the training datasets: sentences and ground-truth body parts.
// Part sets follow the SINC convention (what GPT was asked): locomotion = legs + global
// (pelvis/"buttocks"), bending at the waist adds global, one-handed gestures = that arm.
#include "sinc/dataset_labels.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "sinc/error.h"

namespace sinc {
namespace {

PartSet parts_of(std::initializer_list<BodyPart> ps) {
  PartSet s;
  for (BodyPart p : ps) s.set(p);
  return s;
}
const PartSet kLocomotion = parts_of({PART_GLOBAL, PART_LEFT_LEG, PART_RIGHT_LEG});
const PartSet kBothArms = parts_of({PART_LEFT_ARM, PART_RIGHT_ARM});
const PartSet kAllParts = parts_of({PART_GLOBAL, PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM, PART_LEFT_LEG, PART_RIGHT_LEG});

struct ContentEntry {
  std::vector<std::string> phrases;  // [0] canonical
  PartSet parts;
};

// Bandai contents of sets 1 and 2 (one table: "walk" and "run" are shared).
const std::map<std::string, ContentEntry>& bandai_contents() {
  static const std::map<std::string, ContentEntry> table = {
      {"walk", {{"walk forward", "walk", "walk straight ahead"}, kLocomotion}},
      {"run", {{"run forward", "run", "run straight ahead"}, kLocomotion}},
      {"dash", {{"sprint forward", "dash forward", "run forward very fast"}, kLocomotion}},
      {"walk-back", {{"walk backwards", "step backwards", "walk backward"}, kLocomotion}},
      {"walk-left", {{"walk to the left", "walk towards the left", "walk leftwards", "step sideways to the left", "sidestep to the left"}, kLocomotion}},
      {"walk-right", {{"walk to the right", "walk towards the right", "walk rightwards", "step sideways to the right", "sidestep to the right"}, kLocomotion}},
      {"walk-turn-left", {{"walk and turn left", "walk forward and turn to the left", "walk in a left turn"}, kLocomotion}},
      {"walk-turn-right", {{"walk and turn right", "walk forward and turn to the right", "walk in a right turn"}, kLocomotion}},
      // Bowing pivots at the hips: torso + global (the paper maps "waist" to global).
      {"bow", {{"bow", "take a bow", "bow forward politely", "bow down", "bend forward in a bow"}, parts_of({PART_GLOBAL, PART_TORSO})}},
      {"bye", {{"wave goodbye with the right hand", "wave goodbye", "say goodbye with a wave of the hand"},
               parts_of({PART_RIGHT_ARM})}},
      {"byebye", {{"wave goodbye with both hands", "wave both hands goodbye", "say goodbye waving both hands"},
                  kBothArms}},
      {"guide", {{"show the way with the right hand", "guide someone with a hand gesture", "point the way with the right arm"},
                 parts_of({PART_RIGHT_ARM})}},
      // Measured on the takes: "respond" raises the LEFT hand (left-arm speed 54 deg/s, right 10).
      {"respond", {{"raise the left hand to respond", "respond by raising the left hand", "answer with a raised hand"},
                   parts_of({PART_LEFT_ARM})}},
      {"call", {{"call out with both hands around the mouth", "call someone", "shout to someone with hands at the mouth"},
                kBothArms}},
      {"punch", {{"punch", "throw a punch", "punch forward", "hit forward with the fist"}, parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})}},
      {"kick", {{"kick", "kick forward", "do a kick", "kick with the leg"}, kLocomotion}},
      {"slash", {{"slash with a sword", "swing a sword", "make a slashing motion"}, kAllParts}},
      {"dance-long", {{"dance", "do a dance", "perform a dance"}, kAllParts}},
      {"dance-short", {{"dance", "do a short dance", "perform a dance"}, kAllParts}},
      {"wave-both-hands", {{"wave with both hands", "wave both hands", "wave both arms"}, kBothArms}},
      {"wave-left-hand", {{"wave with the left hand", "wave the left hand", "wave with the left arm"}, parts_of({PART_LEFT_ARM})}},
      {"wave-right-hand", {{"wave with the right hand", "wave the right hand", "wave with the right arm"}, parts_of({PART_RIGHT_ARM})}},
      {"raise-up-both-hands", {{"raise both hands", "raise both hands up", "lift both arms up"}, kBothArms}},
      {"raise-up-left-hand", {{"raise the left hand", "raise the left hand up", "lift the left arm up"}, parts_of({PART_LEFT_ARM})}},
      {"raise-up-right-hand", {{"raise the right hand", "raise the right hand up", "lift the right arm up"}, parts_of({PART_RIGHT_ARM})}},
  };
  return table;
}

// Styles as adverbial phrases ([0] canonical); "normal" has none.
const std::map<std::string, std::vector<std::string>>& bandai_styles() {
  static const std::map<std::string, std::vector<std::string>> table = {
      {"normal", {}},
      {"happy", {"happily", "in a happy way"}},
      {"sad", {"sadly", "in a sad way"}},
      {"angry", {"angrily", "in an angry way"}},
      {"proud", {"proudly", "in a proud way"}},
      {"not-confident", {"without confidence", "timidly"}},
      {"masculinity", {"in a masculine way", "like a man"}},
      {"masculine", {"in a masculine way", "like a man"}},
      {"feminine", {"in a feminine way", "like a woman"}},
      {"childish", {"like a child", "in a childish way"}},
      {"children", {"like a child", "in a childish way"}},
      {"old", {"like an old person", "in an elderly way"}},
      {"elderly", {"like an elderly person", "like an old person"}},
      {"tired", {"in a tired way", "wearily"}},
      {"exhausted", {"in an exhausted way", "wearily"}},
      {"active", {"energetically", "in an active way"}},
      {"youthful", {"in a youthful way", "like a young person"}},
      {"musical", {"like in a musical", "theatrically"}},
      {"giant", {"like a giant", "heavily like a giant"}},
      {"chimpira", {"like a thug", "like a street punk"}},
  };
  return table;
}

struct Hdm05Entry {
  std::vector<std::string> phrases;
  PartSet parts;
};

const std::map<std::string, Hdm05Entry>& hdm05_classes() {
  static const std::map<std::string, Hdm05Entry> table = {
      {"squat1Reps", {{"do a squat", "squat down and stand up", "squat once", "squat", "crouch down and get back up", "crouch"}, kLocomotion}},
      {"hopBothLegs1hops", {{"hop on both legs", "hop forward with both feet", "jump once on both feet", "jump", "jump forward", "hop"}, kLocomotion}},
      // Bending down to the floor: the arm, the torso and the hips (global).
      {"depositFloorR", {{"put something on the floor with the right hand", "bend down and place an object on the floor",
                          "set something down on the floor with the right hand", "bend down and reach to the floor"},
                         parts_of({PART_GLOBAL, PART_TORSO, PART_RIGHT_ARM})}},
      {"grabHighR", {{"reach up and grab something with the right hand", "grab something high up with the right hand",
                      "reach up high with the right arm", "reach up"},
                     parts_of({PART_RIGHT_ARM})}},
      // A front kick is what "do a kick" means to most users; Bandai's few plain kicks alone
      // (4 train clips) gave that prompt a 0.2-0.3 m ankle lift.
      {"kickLFront1Reps", {{"kick forward with the left leg", "do a front kick with the left leg", "kick with the left foot", "kick with the left leg",
                            "do a kick", "kick forward"},
                           parts_of({PART_LEFT_LEG})}},
      {"elbowToKnee1RepsLelbowStart", {{"touch the knee with the opposite elbow", "bring each elbow to the opposite knee",
                                        "touch the left elbow to the right knee", "touch the elbows to the knees"},
                                       parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM, PART_LEFT_LEG, PART_RIGHT_LEG})}},
      {"lieDownFloor", {{"lie down on the floor", "lie down on the ground", "get down and lie on the floor", "lie down", "lie on the floor"}, kAllParts}},
      {"jogLeftCircle4StepsRstart", {{"jog in a circle to the left", "jog around in a left circle", "jog in a small circle turning left", "jog in a circle", "run in a circle"},
                                     kLocomotion}},
      {"rotateArmsBothBackward1Reps", {{"rotate both arms backwards", "circle both arms backwards", "swing both arms around backwards", "circle the arms", "swing the arms around"},
                                       kBothArms}},
      {"sneak2StepsLStart", {{"sneak forward", "sneak forward two steps", "tiptoe forward quietly", "sneak", "creep forward"}, kLocomotion}},
      {"throwBasketball", {{"throw a basketball", "throw a ball with both hands", "shoot a basketball", "throw a ball", "throw"},
                           parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})}},
  };
  return table;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split_on(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  out.erase(std::remove(out.begin(), out.end(), std::string()), out.end());
  return out;
}

std::string join_natural(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? " and " : ", ";
    out += items[i];
  }
  return out;
}

// CMU keywords: (keyword, content, parts), searched in the lower-cased description; the
// first by position gives the content.
struct CmuKeyword {
  const char* keyword;
  const char* content;
  PartSet parts;
};
const std::vector<CmuKeyword>& cmu_keywords() {
  static const std::vector<CmuKeyword> table = {
      {"walk", "walk", kLocomotion},       {"stride", "walk", kLocomotion},
      {"wander", "walk", kLocomotion},     {"terrain", "walk", kLocomotion},
      {"step", "walk", kLocomotion},       {"run", "run", kLocomotion},
      {"jog", "run", kLocomotion},         {"jump", "jump", kLocomotion},
      {"hop", "jump", kLocomotion},        {"climb", "climb", kAllParts},
      {"dance", "dance", kAllParts},       {"pirouette", "dance", kAllParts},
      {"arabesque", "dance", kAllParts},   {"jete", "dance", kAllParts},
      {"punch", "punch", parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})},
      {"strike", "punch", parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})},
      {"box", "punch", parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})},
      {"sword", "swordplay", kAllParts},   {"basketball", "dribble", kAllParts},
      {"dribble", "dribble", kAllParts},   {"shoot", "shoot", kAllParts},
      {"wash", "wash", parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})},
      {"bend", "bend over", parts_of({PART_GLOBAL, PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})},
      {"scoop", "bend over", parts_of({PART_GLOBAL, PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})},
      {"sit", "sit", kLocomotion},         {"turn", "turn", parts_of({PART_GLOBAL})},
      {"balance", "balance", kAllParts},   {"dangle", "sit", kLocomotion},
      {"lift arm", "lift arm", kBothArms}, {"wave", "wave", kBothArms},
      {"kick", "kick", kLocomotion},       {"swing", "swing", kAllParts},
      {"hang", "hang", kAllParts},
  };
  return table;
}

// Item rewrites for CMU descriptions ("forward jumps" is a noun phrase; we want verbs).
const std::map<std::string, std::string>& cmu_item_rewrites() {
  static const std::map<std::string, std::string> table = {
      {"forward jumps", "jump forward"},
      {"forward jump", "jump forward"},
      {"lower self to ground", "lower yourself to the ground"},
      {"dangle legs", "dangle the legs"},
      {"dangle", "dangle the legs"},
      {"legs push off against", "push off with the legs"},
      {"rock back", "rock backwards"},
      {"run/jog", "run"},
      {"punch/strike", "punch"},
      {"swordplay", "fight with a sword"},
      {"wash self", "wash yourself"},
      {"lift arm", "lift an arm"},
      {"slow walk", "walk slowly"},
      {"brisk walk", "walk briskly"},
      {"expressive arms", "move the arms expressively"},
      {"forward dribble", "dribble a basketball forward"},
      {"backward dribble", "dribble a basketball backwards"},
      {"sideways dribble", "dribble a basketball sideways"},
      {"crossover dribble", "do a crossover dribble"},
      {"90-degree left turns", "turn 90 degrees to the left"},
      {"90-degree right turns", "turn 90 degrees to the right"},
      {"low", "dribble low"},
      {"fast free style dribble", "dribble fast freestyle"},
      {"dribble", "dribble a basketball"},
      {"shoot", "shoot the ball"},
      {"pirouette", "do a pirouette"},
      {"pirouettes", "do pirouettes"},
      {"folding arms", "fold the arms"},
      {"bending back", "bend backwards"},
      {"turn step", "do a turn step"},
      {"turn", "turn around"},
  };
  return table;
}

}  // namespace

std::string bandai_strip_prefix(const std::string& label) {
  std::string s = trim(label);
  // "dataset-2_walk" -> "walk"
  if (s.rfind("dataset-", 0) == 0) {
    size_t us = s.find('_');
    if (us != std::string::npos) s = s.substr(us + 1);
  }
  return s;
}

ActionLabels bandai_labels(const std::string& content_in, const std::string& style_in) {
  const std::string content = bandai_strip_prefix(content_in);
  const std::string style = bandai_strip_prefix(style_in);
  auto c = bandai_contents().find(content);
  check(c != bandai_contents().end(), "Bandai-Namco: unknown content label '" + content_in + "'");
  auto s = bandai_styles().find(style);
  check(s != bandai_styles().end(), "Bandai-Namco: unknown style label '" + style_in + "'");
  ActionLabels out;
  out.content = content;
  out.style = style;
  out.parts = c->second.parts;
  const auto& phrases = c->second.phrases;
  const auto& adverbs = s->second;
  if (!adverbs.empty()) out.texts.push_back(phrases[0] + " " + adverbs[0]);
  out.texts.push_back(phrases[0]);
  for (size_t i = 1; i < phrases.size(); ++i) {
    if (!adverbs.empty()) out.texts.push_back(phrases[i] + " " + adverbs[i % adverbs.size()]);
    out.texts.push_back(phrases[i]);
  }
  return out;
}

std::vector<std::string> bandai_known_contents() {
  std::vector<std::string> v;
  for (const auto& kv : bandai_contents()) v.push_back(kv.first);
  return v;
}
std::vector<std::string> bandai_known_styles() {
  std::vector<std::string> v;
  for (const auto& kv : bandai_styles()) v.push_back(kv.first);
  return v;
}

namespace {
// HDM_<actor>_<class>_<number>_<fps>.amc -> the four fields, or throws.
std::vector<std::string> hdm05_fields(const std::string& filename) {
  std::string base = filename.substr(filename.find_last_of('/') == std::string::npos ? 0 : filename.find_last_of('/') + 1);
  const std::string ext = ".amc";
  if (base.size() > ext.size() && base.compare(base.size() - ext.size(), ext.size(), ext) == 0)
    base = base.substr(0, base.size() - ext.size());
  std::vector<std::string> parts = split_on(base, '_');
  check(parts.size() == 5 && parts[0] == "HDM",
        "HDM05: file name '" + filename + "' does not follow HDM_<actor>_<class>_<number>_<fps>.amc");
  return parts;
}
}  // namespace

std::string hdm05_class_from_filename(const std::string& filename) { return hdm05_fields(filename)[2]; }
std::string hdm05_actor_from_filename(const std::string& filename) { return hdm05_fields(filename)[1]; }

ActionLabels hdm05_labels(const std::string& hdm05_class) {
  auto it = hdm05_classes().find(hdm05_class);
  check(it != hdm05_classes().end(), "HDM05: unknown class '" + hdm05_class + "'");
  ActionLabels out;
  out.content = hdm05_class;
  out.texts = it->second.phrases;
  out.parts = it->second.parts;
  return out;
}

std::vector<std::string> hdm05_known_classes() {
  std::vector<std::string> v;
  for (const auto& kv : hdm05_classes()) v.push_back(kv.first);
  return v;
}

ActionLabels cmu_labels(const std::string& description_in, const std::vector<std::string>& kit_sentences) {
  // Drop "(2 subjects - subject A)" style remarks.
  std::string description;
  int depth = 0;
  for (char c : description_in) {
    if (c == '(') ++depth;
    else if (c == ')') depth = std::max(0, depth - 1);
    else if (depth == 0) description += c;
  }
  description = trim(description);
  const std::string low = lower(description);

  ActionLabels out;
  size_t first_pos = std::string::npos;
  for (const CmuKeyword& k : cmu_keywords()) {
    size_t pos = low.find(k.keyword);
    if (pos == std::string::npos) continue;
    out.parts.bits = static_cast<uint8_t>(out.parts.bits | k.parts.bits);
    if (first_pos == std::string::npos || pos < first_pos) {
      first_pos = pos;
      out.content = k.content;
    }
  }
  if (out.content.empty()) {
    out.content = "other";
    out.parts = kAllParts;
  }

  // Sentences: description groups ("a; b") of "context - item, item" turned into verb phrases.
  std::vector<std::string> clauses;
  for (const std::string& group : split_on(low, ';')) {
    std::string context, items_text = group;
    size_t dash = group.find(" - ");
    if (dash != std::string::npos) {
      context = trim(group.substr(0, dash));
      items_text = group.substr(dash + 3);
    }
    std::vector<std::string> items;
    for (const std::string& raw : split_on(items_text, ',')) {
      auto rw = cmu_item_rewrites().find(raw);
      std::string item = rw != cmu_item_rewrites().end() ? rw->second : raw;
      size_t slash;
      while ((slash = item.find('/')) != std::string::npos) item.replace(slash, 1, " or ");
      items.push_back(item);
    }
    if (items.empty()) continue;
    if (context == "dance") items.insert(items.begin(), "dance");
    std::string clause = join_natural(items);
    if (context == "playground") clause += " on the playground";
    clauses.push_back(clause);
  }
  if (!clauses.empty()) out.texts.push_back(join_natural(clauses));
  if (clauses.empty()) out.texts.push_back(description);
  for (const std::string& s : kit_sentences) {
    std::string t = trim(s);
    if (!t.empty()) out.texts.push_back(t);
  }
  out.texts.erase(std::remove(out.texts.begin(), out.texts.end(), std::string()), out.texts.end());
  check(!out.texts.empty(), "CMU: empty description");
  return out;
}

namespace {
// Content per clip file of cmu-extra; jump.bvh repeats hop.bvh (the archive's README) and is
// left out by the finder, walks share Bandai's "walk" content.
const std::map<std::string, ContentEntry>& cmu_extra_contents() {
  static const std::map<std::string, ContentEntry> table = {
      {"walk", {{"walk forward", "walk", "walk straight ahead"}, kLocomotion}},
      {"female-walk", {{"walk forward", "walk in a feminine way", "walk ahead"}, kLocomotion}},
      // Named "jumping-jack" in the archive, but the feet never leave the floor (under 6 cm in all
      // 5 chunks): side bends with the arms overhead and knee raises, a warm-up routine.
      {"jumping-jack", {{"do warm-up exercises", "stretch with the arms over the head and bend to the sides",
                         "do calisthenics", "warm up with stretches and knee raises"}, kAllParts}},
      {"hop", {{"hop forward", "hop on one foot", "jump forward in small hops"}, kLocomotion}},
      {"jump-across", {{"jump across", "jump forward over something", "leap forward"}, kLocomotion}},
      {"box-1", {{"box", "throw punches like a boxer", "punch with both fists"}, parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})}},
      {"box-2", {{"box", "shadow box", "throw punches"}, parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})}},
      {"box-3", {{"box", "punch like a boxer", "throw jabs"}, parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})}},
      {"kick", {{"kick", "kick forward", "do a kick"}, kLocomotion}},
      {"dance", {{"dance", "do a dance", "dance around"}, kAllParts}},
      {"wipe", {{"wipe a surface", "wipe a table with the hand", "clean a surface"}, parts_of({PART_TORSO, PART_RIGHT_ARM})}},
      // Standing, the arms mime breaststrokes.
      {"swim", {{"mime swimming strokes with the arms", "make swimming strokes standing", "move the arms as if swimming"},
                parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})}},
  };
  return table;
}
// The shared content label of each cmu-extra stem (boxing takes are one content).
std::string cmu_extra_content(const std::string& stem) {
  if (stem.rfind("box-", 0) == 0) return "box";
  if (stem == "jumping-jack") return "warm-up";
  if (stem == "female-walk") return "walk";
  return stem;
}
}  // namespace

ActionLabels cmu_extra_labels(const std::string& stem) {
  auto it = cmu_extra_contents().find(stem);
  check(it != cmu_extra_contents().end(), "CMU extra: unknown clip '" + stem + "'");
  ActionLabels out;
  out.content = cmu_extra_content(stem);
  out.texts = it->second.phrases;
  out.parts = it->second.parts;
  return out;
}

std::vector<std::string> cmu_extra_known_stems() {
  std::vector<std::string> v;
  for (const auto& kv : cmu_extra_contents()) v.push_back(kv.first);
  return v;
}

namespace {
// Clips named by their file or animation (DeepMimic, Quaternius): content, sentences, parts.
struct NamedClipEntry {
  const char* content;
  std::vector<std::string> phrases;
  PartSet parts;
};
const std::map<std::string, NamedClipEntry>& deepmimic_contents() {
  static const std::map<std::string, NamedClipEntry> table = {
      {"backflip", {"backflip", {"do a backflip", "flip backwards", "do a back somersault"}, kAllParts}},
      {"cartwheel", {"cartwheel", {"do a cartwheel", "cartwheel sideways", "turn a cartwheel"}, kAllParts}},
      {"crawl", {"crawl", {"crawl on all fours", "crawl forward", "crawl on hands and knees"}, kAllParts}},
      {"dance_a", {"dance", {"dance", "do a dance", "dance in place"}, kAllParts}},
      {"dance_b", {"dance", {"dance", "do a dance", "dance energetically"}, kAllParts}},
      {"dance_spin", {"dance", {"dance and spin", "spin while dancing", "do a dance spin"}, kAllParts}},
      {"getup_facedown", {"get-up", {"get up from lying face down", "stand up from the floor", "get up off the ground"}, kAllParts}},
      {"getup_faceup", {"get-up", {"get up from lying on the back", "stand up from lying down", "get up off the floor"}, kAllParts}},
      {"jog", {"run", {"jog forward", "jog", "run slowly forward"}, kLocomotion}},
      {"jump", {"jump", {"jump forward", "jump", "leap forward"}, kLocomotion}},
      {"kick", {"kick", {"kick", "kick forward", "do a kick"}, kLocomotion}},
      {"punch", {"punch", {"punch", "throw a punch", "punch forward"}, parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM})}},
      {"roll", {"roll", {"roll forward on the ground", "do a forward roll", "tumble forward"}, kAllParts}},
      {"run", {"run", {"run forward", "run", "run straight ahead"}, kLocomotion}},
      {"sideflip", {"sideflip", {"do a side flip", "flip sideways", "do an aerial"}, kAllParts}},
      {"spin", {"spin", {"spin around", "turn around on the spot", "spin in place"}, kLocomotion}},
      {"spinkick", {"kick", {"do a spinning kick", "spin and kick", "do a roundhouse kick"}, kLocomotion}},
      {"stealthy_walk", {"sneak2StepsLStart", {"sneak forward", "walk stealthily", "creep forward"}, kLocomotion}},
      {"walk", {"walk", {"walk forward", "walk", "walk straight ahead"}, kLocomotion}},
      {"zombie_walk", {"zombie-walk", {"walk like a zombie", "shamble forward like a zombie", "zombie walk"}, kAllParts}},
  };
  return table;
}

ActionLabels named_clip_labels(const std::map<std::string, NamedClipEntry>& table, const std::string& name,
                               const std::string& unknown) {
  auto it = table.find(name);
  check(it != table.end(), unknown + " '" + name + "'");
  ActionLabels out;
  out.content = it->second.content;
  out.texts = it->second.phrases;
  out.parts = it->second.parts;
  return out;
}
}  // namespace

ActionLabels deepmimic_labels(const std::string& stem) {
  return named_clip_labels(deepmimic_contents(), stem, "DeepMimic: unknown clip");
}

std::vector<std::string> deepmimic_known_stems() {
  std::vector<std::string> v;
  for (const auto& kv : deepmimic_contents()) v.push_back(kv.first);
  return v;
}

namespace {
const PartSet kArmsTorso = parts_of({PART_TORSO, PART_LEFT_ARM, PART_RIGHT_ARM});
const std::map<std::string, NamedClipEntry>& quaternius_contents() {
  static const std::map<std::string, NamedClipEntry> table = {
      {"Crouch_Idle_Loop", {"crouch", {"crouch", "stay crouched down", "crouch and wait"}, kLocomotion}},
      {"Dance_Loop", {"dance", {"dance", "dance in place", "do a dance"}, kAllParts}},
      {"Death01", {"fall-down", {"fall down and lie on the ground", "collapse to the floor", "fall over backwards"}, kAllParts}},
      {"Driving_Loop", {"drive", {"sit and drive a car", "steer a car while sitting", "drive"}, kAllParts}},
      {"Fixing_Kneeling", {"kneel", {"kneel and fix something", "kneel down and work with the hands", "kneel on one knee"}, kAllParts}},
      {"Hit_Chest", {"hit", {"get hit in the chest", "recoil from a blow to the chest", "flinch back"}, kAllParts}},
      {"Hit_Head", {"hit", {"get hit on the head", "recoil from a blow to the head", "flinch from a blow"}, kAllParts}},
      {"Idle_Loop", {"idle", {"stand still", "stand idle", "stand and wait"}, kAllParts}},
      {"Idle_Talking_Loop", {"talk", {"stand and talk with the hands", "talk while gesturing", "chat with gestures"}, kArmsTorso}},
      {"Idle_Torch_Loop", {"hold-torch", {"stand holding up a torch", "hold up a torch", "stand with a torch"}, kArmsTorso}},
      {"Interact", {"interact", {"reach out and press something", "reach forward with the hand", "interact with something"}, kArmsTorso}},
      {"Jump_Start", {"jump", {"crouch and jump up", "take off for a jump", "jump up"}, kLocomotion}},
      {"Jump_Land", {"jump", {"land from a jump", "land on both feet", "come down from a jump"}, kLocomotion}},
      {"PickUp_Table", {"pick-up", {"pick something up from a table", "pick up an object", "lift something off a table"}, kArmsTorso}},
      {"Pistol_Aim_Down", {"pistol", {"aim a pistol down", "point a gun downwards", "aim low with a pistol"}, kArmsTorso}},
      {"Pistol_Aim_Neutral", {"pistol", {"aim a pistol", "point a gun forward", "aim with a pistol"}, kArmsTorso}},
      {"Pistol_Aim_Up", {"pistol", {"aim a pistol up", "point a gun upwards", "aim high with a pistol"}, kArmsTorso}},
      {"Pistol_Idle_Loop", {"pistol", {"stand holding a pistol", "hold a gun", "wait with a pistol"}, kArmsTorso}},
      {"Pistol_Reload", {"pistol", {"reload a pistol", "reload a gun", "put a new magazine in a pistol"}, kArmsTorso}},
      {"Pistol_Shoot", {"pistol", {"shoot a pistol", "fire a gun", "shoot with a pistol"}, kArmsTorso}},
      {"Punch_Cross", {"punch", {"throw a cross punch", "punch", "punch with the rear hand"}, kArmsTorso}},
      {"Punch_Jab", {"punch", {"throw a jab", "punch", "jab with the lead hand"}, kArmsTorso}},
      {"Punch_Enter", {"fight-stance", {"raise the fists to fight", "get into a boxing stance", "put up the fists"}, kArmsTorso}},
      {"Push_Loop", {"push", {"push something heavy", "push forward with both hands", "push a heavy object"}, kAllParts}},
      {"Roll_RM", {"roll", {"roll forward on the ground", "do a forward roll", "tumble forward"}, kAllParts}},
      {"Sitting_Enter", {"sit-down", {"sit down", "sit down on a chair", "take a seat"}, kAllParts}},
      {"Sitting_Exit", {"stand-up", {"stand up from sitting", "get up from a chair", "rise from a seat"}, kAllParts}},
      {"Sitting_Idle_Loop", {"sit", {"sit still", "sit on a chair", "stay seated"}, kAllParts}},
      {"Sitting_Talking_Loop", {"sit", {"sit and talk", "talk while sitting", "sit and gesture with the hands"}, kAllParts}},
      {"Spell_Simple_Enter", {"spell", {"raise the hands to cast a spell", "get ready to cast a spell", "start a spell"}, kArmsTorso}},
      {"Spell_Simple_Exit", {"spell", {"lower the hands after a spell", "finish casting a spell", "end a spell"}, kArmsTorso}},
      {"Spell_Simple_Idle_Loop", {"spell", {"hold a spell in the hands", "channel a spell", "keep casting a spell"}, kArmsTorso}},
      {"Spell_Simple_Shoot", {"spell", {"cast a spell", "throw a spell forward", "shoot a spell"}, kArmsTorso}},
      {"Sword_Attack_RM", {"slash", {"attack with a sword", "slash with a sword", "swing a sword"}, kAllParts}},
      {"Sword_Idle", {"sword", {"stand holding a sword", "hold a sword ready", "wait with a sword"}, kArmsTorso}},
      // Left out (quaternius_included): the T-pose, and loops played in place.
      {"A_TPose", {"", {"stand in a t-pose"}, kAllParts}},
      {"Crouch_Fwd_Loop", {"", {"walk crouched"}, kLocomotion}},
      {"Jog_Fwd_Loop", {"", {"jog forward"}, kLocomotion}},
      {"Jump_Loop", {"", {"fly through the air"}, kLocomotion}},
      {"Roll", {"", {"roll forward"}, kAllParts}},
      {"Sprint_Loop", {"", {"sprint forward"}, kLocomotion}},
      {"Swim_Fwd_Loop", {"", {"swim forward"}, kAllParts}},
      {"Swim_Idle_Loop", {"", {"tread water"}, kAllParts}},
      {"Sword_Attack", {"", {"attack with a sword"}, kAllParts}},
      {"Walk_Formal_Loop", {"", {"walk formally"}, kLocomotion}},
      {"Walk_Loop", {"", {"walk"}, kLocomotion}},
  };
  return table;
}
}  // namespace

ActionLabels quaternius_labels(const std::string& animation) {
  return named_clip_labels(quaternius_contents(), animation, "Quaternius: unknown animation");
}

bool quaternius_included(const std::string& animation) {
  auto it = quaternius_contents().find(animation);
  return it != quaternius_contents().end() && *it->second.content != '\0';
}

ActionLabels reactidle_labels(const std::string& style) {
  check(style == "acted" || style == "genuine", "ReActIdle: unknown take kind '" + style + "' (acted or genuine)");
  ActionLabels out;
  out.content = "idle";
  out.style = style;
  // Standing idle moves nothing on purpose: every part is "used" (held still), so nothing is
  // composed onto it by accident.
  out.parts = kAllParts;
  out.texts = {"stand still", "stand idle", "stand in place", "stand and wait", "stand still and look around",
               "stand idle shifting the weight", "stand", "wait", "do nothing", "idle"};
  return out;
}

std::vector<std::string> dataset_action_phrases() {
  std::vector<std::string> out;
  for (const auto& kv : bandai_contents()) out.insert(out.end(), kv.second.phrases.begin(), kv.second.phrases.end());
  for (const auto& kv : bandai_styles()) out.insert(out.end(), kv.second.begin(), kv.second.end());
  for (const auto& kv : hdm05_classes()) out.insert(out.end(), kv.second.phrases.begin(), kv.second.phrases.end());
  for (const auto& kv : cmu_extra_contents()) out.insert(out.end(), kv.second.phrases.begin(), kv.second.phrases.end());
  // The CMU subset's contents as its descriptions name them (cmu_labels reads them from the
  // archive's index; the keyword table also lists actions no clip of the subset shows, e.g. "sit").
  for (const char* p : {"climb", "dance", "dribble a basketball", "fight with a sword", "wash yourself", "bend over",
                        "scoop up", "jump", "balance", "punch", "run", "walk"})
    out.push_back(p);
  for (const auto& kv : deepmimic_contents()) out.insert(out.end(), kv.second.phrases.begin(), kv.second.phrases.end());
  for (const auto& kv : quaternius_contents())
    if (quaternius_included(kv.first)) out.insert(out.end(), kv.second.phrases.begin(), kv.second.phrases.end());
  const auto idle = reactidle_labels("acted").texts;
  out.insert(out.end(), idle.begin(), idle.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace sinc
