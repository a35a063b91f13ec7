// The labeler's knowledge, written as compact tables so it reads like a dictionary.
//
// Action lines: "lemma(s) | global torso arms arm_mode legs leg_mode | flags"
//   scores in [0,1] are the typical involvement; arm/leg mode 1 = one limb, 2 = both;
//   flags: g = generic (a body-noun object decides the part), n = usable as a noun after an
//   article, c = contact verb (its body-noun object is a target), l = light verb (no parts).
// Annotation conventions (also for the evaluation set) are in docs/LABELER.md: global means
// the pelvis travels, turns or drops; natural arm swing while walking is not "involved".
#include "labeler_lexicon.h"

#include <sstream>

#include "sinc/error.h"

namespace sinc {
namespace labeler_detail {
namespace {

const char* const kActions = R"(
walk        | .95 .05 .20 2 .95 2 | n
stroll      | .95 .05 .20 2 .95 2 | n
wander      | .95 .05 .20 2 .95 2 |
amble       | .95 .05 .20 2 .95 2 |
stride      | .95 .05 .20 2 .95 2 | n
strut       | .95 .10 .30 2 .95 2 |
pace        | .95 .05 .20 2 .95 2 |
march       | .85 .05 .40 2 .95 2 | n
hike        | .95 .10 .30 2 .95 2 | n
step        | .80 .05 .15 2 .90 2 | n
sidestep    | .90 .05 .15 2 .90 2 |
side step   | .90 .05 .15 2 .90 2 |
shuffle     | .90 .05 .15 2 .90 2 |
limp        | .95 .35 .20 2 .95 2 |
tiptoe      | .90 .05 .20 2 .95 2 |
tip toe     | .90 .05 .20 2 .95 2 |
sneak       | .95 .45 .40 2 .95 2 |
creep       | .95 .45 .40 2 .95 2 |
stumble     | .95 .45 .40 2 .95 2 |
stagger     | .95 .45 .40 2 .95 2 |
go          | .75 .05 .15 2 .75 2 |
run         | .95 .10 .45 2 .95 2 | n
jog         | .95 .05 .40 2 .95 2 | n
sprint      | .95 .10 .45 2 .95 2 | n
dash        | .95 .10 .45 2 .95 2 | n
trot        | .95 .05 .40 2 .95 2 |
race        | .95 .10 .45 2 .95 2 |
flee        | .95 .10 .45 2 .95 2 |
skip        | .95 .05 .45 2 .95 2 |
hop         | .90 .05 .40 2 .95 2 | n
jump        | .95 .10 .45 2 .95 2 | n
leap        | .95 .10 .45 2 .95 2 | n
bounce      | .90 .05 .30 2 .90 2 |
jumping jack| .95 .10 .95 2 .95 2 | n
jump rope   | .95 .10 .90 2 .95 2 |
skip rope   | .95 .10 .90 2 .95 2 |
lunge       | .85 .10 .15 2 .95 2 | n
moonwalk    | .95 .05 .30 2 .95 2 | n
climb       | .95 .45 .90 2 .95 2 |
crawl       | .95 .45 .90 2 .95 2 |
swim        | .95 .50 .95 2 .90 2 |
ski         | .95 .45 .70 2 .95 2 |
skate       | .95 .40 .40 2 .95 2 |
dribble     | .85 .10 .20 2 .90 2 |
ride        | .90 .20 .80 2 .85 2 |
cycle       | .90 .20 .80 2 .90 2 |
pedal       | .20 .05 .10 2 .95 2 |
turn        | .90 .20 .10 2 .45 2 | g
spin        | .95 .20 .30 2 .45 2 | n
pivot       | .90 .10 .10 2 .45 2 |
rotate      | .80 .20 .10 2 .30 2 | g
face        | .80 .20 .05 2 .40 2 |
sit         | .90 .45 .10 2 .90 2 |
sit down    | .90 .45 .10 2 .90 2 |
sit up      | .40 .95 .40 2 .40 2 | n
stand       | .30 .05 .05 2 .35 2 |
stand up    | .90 .45 .15 2 .90 2 |
get up      | .95 .70 .45 2 .90 2 |
rise        | .90 .45 .15 2 .90 2 |
lie         | .95 .80 .45 2 .90 2 |
lie down    | .95 .80 .45 2 .90 2 |
lay down    | .95 .80 .45 2 .90 2 |
squat       | .90 .20 .40 2 .95 2 | n
crouch      | .90 .50 .20 2 .90 2 |
kneel       | .90 .20 .10 2 .90 2 |
fall        | .95 .80 .45 2 .90 2 | n
fall down   | .95 .80 .45 2 .90 2 |
trip        | .95 .70 .45 2 .90 2 |
collapse    | .95 .80 .45 2 .90 2 |
bend        | .45 .95 .15 2 .10 2 | g
bend over   | .45 .95 .15 2 .10 2 |
lean        | .40 .95 .10 2 .10 2 |
bow         | .40 .95 .20 2 .10 2 | n
stoop       | .45 .95 .15 2 .10 2 |
twist       | .45 .90 .20 2 .20 2 | gn
sway        | .80 .80 .20 2 .40 2 |
wiggle      | .60 .60 .20 2 .30 2 | g
push up     | .90 .80 .95 2 .40 2 | n
pushup      | .90 .80 .95 2 .40 2 | n
situp       | .40 .95 .40 2 .40 2 | n
cartwheel   | .95 .90 .95 2 .95 2 | n
somersault  | .95 .90 .95 2 .95 2 | n
handstand   | .95 .90 .95 2 .95 2 | n
flip        | .95 .90 .70 2 .95 2 | n
backflip    | .95 .90 .70 2 .95 2 | n
roll        | .95 .90 .60 2 .80 2 | gn
yoga        | .80 .80 .80 2 .80 2 | n
balance     | .20 .10 .40 2 .80 2 |
stretch     | .20 .60 .60 2 .20 2 | gn
exercise    | .70 .60 .70 2 .70 2 | n
wave        | .05 .05 .95 1 .05 2 | n
salute      | .05 .05 .95 1 .05 2 | n
bye         | .05 .05 .90 1 .05 2 |
goodbye     | .05 .05 .90 1 .05 2 |
byebye      | .05 .05 .90 1 .05 2 |
hello       | .05 .05 .85 1 .05 2 |
greet       | .05 .10 .80 1 .05 2 |
raise       | .05 .05 .85 1 .05 2 | g
raise up    | .05 .05 .85 1 .05 2 | g
lift        | .10 .10 .85 2 .10 2 | g
hold        | .05 .05 .80 1 .05 2 | g
hold up     | .05 .05 .85 1 .05 2 | g
extend      | .05 .05 .80 1 .05 2 | g
move        | .30 .20 .40 1 .30 2 | g
shake       | .05 .30 .60 2 .05 2 | g
swing       | .30 .70 .90 2 .30 2 | g
circle      | .05 .05 .20 2 .05 2 | g
cross       | .05 .05 .70 2 .05 2 | g
flex        | .05 .10 .80 2 .05 2 | g
clap        | .05 .05 .95 2 .05 2 | n
applaud     | .05 .05 .95 2 .05 2 |
point       | .05 .10 .95 1 .05 2 |
gesture     | .05 .10 .85 1 .05 2 | n
gesticulate | .05 .10 .90 2 .05 2 |
beckon      | .05 .05 .90 1 .05 2 |
call        | .05 .05 .80 1 .05 2 |
guide       | .05 .10 .80 1 .05 2 |
respond     | .05 .10 .70 1 .05 2 |
signal      | .05 .05 .85 1 .05 2 |
shrug       | .05 .45 .90 2 .05 2 | n
punch       | .10 .45 .95 1 .10 2 | n
jab         | .10 .40 .95 1 .10 2 | n
box         | .40 .40 .95 2 .40 2 |
spar        | .50 .40 .95 2 .50 2 |
fight       | .60 .60 .90 2 .60 2 | n
strike      | .10 .40 .90 1 .10 2 |
hit         | .10 .40 .90 1 .10 2 |
slap        | .05 .20 .90 1 .05 2 |
slash       | .30 .45 .90 1 .30 2 | n
stab        | .10 .40 .90 1 .10 2 |
block       | .05 .20 .90 1 .05 2 |
throw       | .20 .45 .90 1 .40 2 | n
toss        | .10 .30 .90 1 .10 2 |
pitch       | .40 .60 .90 1 .50 2 |
catch       | .05 .10 .90 2 .05 2 |
shoot       | .30 .30 .90 2 .30 2 | n
serve       | .40 .70 .90 1 .40 2 | n
bowl        | .90 .70 .90 1 .90 2 |
drink       | .05 .40 .90 1 .05 2 | n
eat         | .05 .20 .90 1 .05 2 |
sip         | .05 .40 .90 1 .05 2 |
comb        | .05 .10 .90 1 .05 2 |
brush       | .05 .10 .90 1 .05 2 |
type        | .05 .05 .90 2 .05 2 |
write       | .05 .05 .90 1 .05 2 |
draw        | .05 .05 .90 1 .05 2 |
paint       | .05 .10 .90 1 .05 2 |
wipe        | .05 .20 .90 1 .05 2 |
scrub       | .05 .20 .90 1 .05 2 |
clean       | .10 .30 .80 1 .10 2 |
knock       | .05 .05 .90 1 .05 2 |
stir        | .05 .05 .90 1 .05 2 |
conduct     | .05 .30 .90 2 .05 2 |
talk        | .05 .10 .30 1 .05 2 |
pick up     | .45 .80 .80 1 .45 2 |
pick        | .30 .50 .80 1 .30 2 |
put         | .10 .20 .80 1 .10 2 | g
put down    | .30 .60 .80 1 .30 2 |
place       | .20 .40 .80 1 .20 2 | g
deposit     | .40 .80 .80 1 .40 2 |
grab        | .10 .20 .90 1 .10 2 |
grasp       | .05 .10 .90 1 .05 2 |
take        | .05 .10 .60 1 .05 2 | l
reach       | .10 .45 .90 1 .10 2 |
hug         | .05 .20 .95 2 .05 2 | n
embrace     | .05 .20 .95 2 .05 2 |
row         | .10 .80 .95 2 .10 2 |
paddle      | .10 .70 .95 2 .10 2 |
flap        | .05 .05 .95 2 .05 2 |
curl        | .05 .05 .90 1 .05 2 | g
push        | .40 .40 .90 2 .40 2 |
pull        | .40 .40 .90 2 .40 2 |
carry       | .10 .10 .90 2 .10 2 |
drag        | .60 .40 .90 2 .60 2 |
juggle      | .05 .05 .95 2 .05 2 |
hang        | .40 .40 .95 2 .45 2 |
touch       | .05 .10 .85 1 .05 2 | c
scratch     | .05 .10 .90 1 .05 2 | c
rub         | .05 .10 .90 1 .05 2 | c
pat         | .05 .05 .90 1 .05 2 | c
cover       | .05 .05 .90 1 .05 2 | c
tap         | .05 .05 .80 1 .05 2 | g
shake hand  | .05 .05 .90 1 .05 2 |
thumb up    | .05 .05 .90 1 .05 2 |
blow kiss   | .05 .20 .85 1 .05 2 |
kiss        | .05 .30 .50 1 .05 2 |
kick        | .45 .20 .30 2 .95 1 | n
stomp       | .10 .05 .10 2 .90 1 |
stamp       | .10 .05 .10 2 .90 1 |
look        | .05 .90 .05 2 .05 2 | n
glance      | .05 .90 .05 2 .05 2 | n
gaze        | .05 .90 .05 2 .05 2 |
stare       | .05 .85 .05 2 .05 2 |
peek        | .05 .90 .05 2 .05 2 |
watch       | .05 .80 .05 2 .05 2 |
nod         | .05 .95 .05 2 .05 2 | n
headbang    | .05 .95 .05 2 .05 2 |
yawn        | .05 .70 .50 2 .05 2 | n
breathe     | .05 .40 .10 2 .05 2 |
dance       | .90 .50 .50 2 .90 2 | n
waltz       | .90 .45 .80 2 .90 2 | n
tango       | .90 .45 .80 2 .90 2 | n
salsa       | .90 .45 .50 2 .90 2 | n
ballet      | .90 .45 .50 2 .90 2 | n
pirouette   | .90 .40 .40 2 .90 2 | n
breakdance  | .95 .90 .90 2 .95 2 | n
tap dance   | .40 .05 .10 2 .95 2 | n
do          | 0 0 0 2 0 2 | l
make        | 0 0 0 2 0 2 | l
perform     | 0 0 0 2 0 2 | l
give        | 0 0 0 2 0 2 | l
play        | 0 0 0 2 0 2 | l
have        | 0 0 0 2 0 2 | l
get         | 0 0 0 2 0 2 | l
keep        | 0 0 0 2 0 2 | l
try         | 0 0 0 2 0 2 | l
start       | 0 0 0 2 0 2 | l
begin       | 0 0 0 2 0 2 | l
continue    | 0 0 0 2 0 2 | l
)";

// Objects that imply how the body is used: "lemma | global torso arms arm_mode legs leg_mode".
const char* const kObjects = R"(
guitar     | .05 .10 .90 2 .05 2
violin     | .05 .30 .90 2 .05 2
piano      | .05 .10 .90 2 .05 2
drum       | .05 .10 .90 2 .40 2
keyboard   | .05 .05 .90 2 .05 2
phone      | .05 .10 .80 1 .05 2
cup        | .05 .20 .80 1 .05 2
glass      | .05 .20 .80 1 .05 2
bottle     | .05 .20 .80 1 .05 2
spoon      | .05 .05 .80 1 .05 2
fork       | .05 .05 .80 1 .05 2
sword      | .20 .30 .80 1 .20 2
bat        | .30 .70 .90 2 .30 2
club       | .10 .70 .90 2 .30 2
racket     | .30 .50 .80 1 .30 2
rope       | .30 .30 .90 2 .30 2
bicycle    | .90 .20 .80 2 .90 2
bike       | .90 .20 .80 2 .90 2
ladder     | .95 .40 .90 2 .95 2
stair      | .90 .05 .10 2 .90 2
staircase  | .90 .05 .10 2 .90 2
door       | .10 .10 .70 1 .10 2
box        | .10 .20 .80 2 .10 2
frisbee    | .10 .30 .80 1 .10 2
dumbbell   | .05 .10 .90 2 .05 2
weight     | .20 .20 .90 2 .20 2
barbell    | .30 .30 .90 2 .30 2
headphone  | .05 .60 .85 2 .05 2
hat        | .05 .10 .80 1 .05 2
umbrella   | .05 .05 .80 1 .05 2
oar        | .10 .70 .90 2 .10 2
kite       | .10 .10 .80 2 .10 2
toothbrush | .05 .05 .80 1 .05 2
)";

// Body-part nouns: "lemma class [plural]" with class arm/leg/torso/global.
const char* const kBodyNouns = R"(
hand arm
arm arm
fist arm
finger arm
thumb arm
palm arm
wrist arm
elbow arm
forearm arm
bicep arm
shoulder arm plural
leg leg
knee leg
foot leg
toe leg
heel leg
ankle leg
thigh leg
shin leg
calf leg
head torso
neck torso
chest torso
back torso
torso torso
spine torso
trunk torso
face torso
chin torso
ear torso
eye torso
nose torso
mouth torso
belly torso
stomach torso
abdomen torso
hip global
pelvis global
waist global
buttock global
butt global
bottom global
)";

const char* const kNeutral = R"(
a an the his her their your my its our this that these those some any
something someone somebody anything object thing stuff item
person man woman men women boy girl child kid guy lady people human figure character actor dancer
he she they i you we it him them me us himself herself themselves
is are was were be been being am does did done
and or then while as but also again repeatedly once twice time times
slowly quickly fast slow quick gently softly hard happily sadly angrily confidently
enthusiastically quietly carefully deeply lightly loudly briskly casually calmly
in place still there here very really just only
up down forward forwards backward backwards sideways around left right
side air ground floor room music body
high low big small heavy light long short uneven
)";

const char* const kInstrumentPreps = "with using use by";
const char* const kTargetPreps =
    "on over above to toward towards at behind across around against into onto under below near "
    "from off in upon between along beside past through of for";
const char* const kDeterminers =
    "the a an his her their your my its our both two one either each single opposite other and "
    "left right upper lower high raised outstretched";

const char* const kIrregular = R"(
ran run running run sat sit sitting sit stood stand lay lie lying lie lain lie
threw throw thrown throw caught catch fell fall fallen fall went go gone go swam swim
rode ride knelt kneel bent bend took take got get held hold hung hang swung swing spun spin
struck strike hit hit rose rise risen rise drew draw drawn draw wrote write ate eat drank drink
drunk drink did do does do made make gave give given give feet foot teeth tooth men man women woman
leapt leap crept creep dove dive fought fight waved wave hopped hop
)";

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split_bar(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t bar = line.find('|', start);
    fields.push_back(trim(line.substr(start, bar == std::string::npos ? std::string::npos : bar - start)));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  return fields;
}

ActionProfile parse_profile(const std::string& text, const std::string& line) {
  const auto v = split_words(text);
  check(v.size() == 6, "labeler lexicon: bad profile in line '" + line + "'");
  ActionProfile p;
  p.global = std::stof(v[0]);
  p.torso = std::stof(v[1]);
  p.arms = std::stof(v[2]);
  p.arm_mode = v[3] == "1" ? LIMB_ONE : LIMB_BOTH;
  p.legs = std::stof(v[4]);
  p.leg_mode = v[5] == "1" ? LIMB_ONE : LIMB_BOTH;
  return p;
}

std::unordered_set<std::string> word_set(const char* text) {
  const auto words = split_words(text);
  return {words.begin(), words.end()};
}

Lexicon build_lexicon() {
  Lexicon lex;
  std::istringstream actions(kActions);
  for (std::string line; std::getline(actions, line);) {
    if (trim(line).empty()) continue;
    const auto f = split_bar(line);
    check(f.size() == 3, "labeler lexicon: bad action line '" + line + "'");
    ActionEntry e;
    e.lemmas = split_words(f[0]);
    e.profile = parse_profile(f[1], line);
    for (char c : f[2]) {
      if (c == 'g') e.flags |= ACTION_GENERIC;
      if (c == 'n') e.flags |= ACTION_NOUN;
      if (c == 'c') e.flags |= ACTION_CONTACT;
      if (c == 'l') e.flags |= ACTION_LIGHT;
    }
    lex.max_phrase_len = std::max(lex.max_phrase_len, e.lemmas.size());
    for (const auto& w : e.lemmas) lex.known.insert(w);
    lex.actions.push_back(std::move(e));
  }
  std::istringstream objects(kObjects);
  for (std::string line; std::getline(objects, line);) {
    if (trim(line).empty()) continue;
    const auto f = split_bar(line);
    check(f.size() == 2, "labeler lexicon: bad object line '" + line + "'");
    lex.objects[f[0]] = parse_profile(f[1], line);
    lex.known.insert(f[0]);
  }
  std::istringstream nouns(kBodyNouns);
  for (std::string line; std::getline(nouns, line);) {
    const auto f = split_words(line);
    if (f.empty()) continue;
    check(f.size() >= 2, "labeler lexicon: bad body noun line '" + line + "'");
    BodyNoun n;
    n.body_class = f[1] == "arm" ? BODY_ARM : f[1] == "leg" ? BODY_LEG : f[1] == "torso" ? BODY_TORSO : BODY_GLOBAL;
    n.plural_by_default = f.size() > 2 && f[2] == "plural";
    lex.body_nouns[f[0]] = n;
    lex.known.insert(f[0]);
  }
  lex.neutral = word_set(kNeutral);
  lex.instrument_preps = word_set(kInstrumentPreps);
  lex.target_preps = word_set(kTargetPreps);
  lex.determiners = word_set(kDeterminers);
  const auto irregular = split_words(kIrregular);
  check(irregular.size() % 2 == 0, "labeler lexicon: odd irregular table");
  for (size_t i = 0; i + 1 < irregular.size(); i += 2) lex.irregular[irregular[i]] = irregular[i + 1];
  return lex;
}

}  // namespace

const Lexicon& lexicon() {
  static const Lexicon lex = build_lexicon();
  return lex;
}

Lemma lemmatize(const std::string& token, const Lexicon& lex) {
  auto known = [&](const std::string& w) { return lex.known.count(w) > 0; };
  if (known(token)) return {token, false, true};
  if (auto it = lex.irregular.find(token); it != lex.irregular.end())
    return {it->second, token == "feet" || token == "teeth", known(it->second)};
  const size_t n = token.size();
  auto ends = [&](const char* suffix) {
    const size_t k = std::char_traits<char>::length(suffix);
    return n > k + 1 && token.compare(n - k, k, suffix) == 0;
  };
  std::vector<std::string> candidates;
  bool plural = false;
  if (ends("ing")) {
    const std::string stem = token.substr(0, n - 3);
    candidates = {stem, stem + "e"};
    if (stem.size() >= 2 && stem[stem.size() - 1] == stem[stem.size() - 2]) candidates.push_back(stem.substr(0, stem.size() - 1));
    if (ends("ying")) candidates.push_back(token.substr(0, n - 4) + "ie");
  } else if (ends("ied")) {
    candidates = {token.substr(0, n - 3) + "y"};
  } else if (ends("ed")) {
    const std::string stem = token.substr(0, n - 2);
    candidates = {stem, stem + "e"};
    if (stem.size() >= 2 && stem[stem.size() - 1] == stem[stem.size() - 2]) candidates.push_back(stem.substr(0, stem.size() - 1));
  } else if (ends("ies")) {
    candidates = {token.substr(0, n - 3) + "y"};
    plural = true;
  } else if (ends("es") || ends("s")) {
    if (ends("es")) candidates.push_back(token.substr(0, n - 2));
    candidates.push_back(token.substr(0, n - 1));
    plural = true;
  }
  for (const auto& c : candidates)
    if (known(c)) return {c, plural, true};
  return {token, false, false};
}

}  // namespace labeler_detail
}  // namespace sinc
