"""The rule planner: an offline, deterministic parser from an English instruction to Pick / Put / Open / Close.

It stands in for the paper's LLM planner when no model is at hand, and gives the LLM a baseline. Noun phrases
are resolved by ``lexicon`` (longest match over category labels and common synonyms, the "towel for my hands" ->
"hand towel" compound rule, and an embedding fallback for descriptions such as "the thing I wear on my wrist").
The output goes through ``checker.check_plan`` afterwards (``parser_accuracy`` and ``plan_cmd`` do that), which
places the ``Open`` sub-goals the gold convention wants.

What the grammar covers
-----------------------
1. Normalisation: lower case, contractions expanded ("don't" -> "do not", "I'd" -> "i would", "it's" -> "it is",
   "let's" -> "let us"), possessive 's dropped, hyphens split.
2. Noun phrases are tagged first (so "kitchen sink" stays a sink), then fillers are removed: politeness ("please",
   "for me", "thanks"), time ("later", "for now", "afterwards", "in the evening", "when you're done", "first" -
   order comes from the plan checker, which moves an ``Open`` up when a step needs it), "somewhere", "all over
   the place", "behind you", "too", "any more", idioms that only point back ("could you take care of that"), and
   room phrases ("in the kitchen", "in the living room": a room is never a receptacle).
3. Clauses are split at , ; : . ? ! and at "and", "then", "so", "but", "after that", "next" (not "next to"),
   "finally", "lastly". Leading connectives and politeness are stripped from each clause: "first", "once",
   "before", "when", "could you", "would you mind", "I'd like you to", "you'll have to", "go ahead and",
   "make sure (that)", "let's", "help me", "just" ...
4. Each clause is read in the first of these forms that fits:

   - imperative, verb first: pick (up) / grab / fetch / lift / collect / retrieve X [from S] -> Pick;
     take / get / bring / carry / hand / pass / give X -> Pick ("hand me X"), or Put with "to / over to / into /
     onto / inside" R ("take X from S to R", "bring X to R", "carry X over to R", "get X out of C"); hold (on
     to) X / keep holding X / keep X
     in hand -> Pick; put / place / set / move / drop / store / stash / return / hang / toss / throw / lay /
     pop / transfer / hide X (away / back / down / over) on / in / into / onto / to / over to / inside R -> Put (a
     Pick first when the hand does not hold X); "put X inside" / "put X in there" -> R is the last receptacle
     mentioned; keep X in R / leave X on R / leave X there -> Put; leave / keep C open -> C must be open
     (an ``Open`` unless the plan already opened it); open C -> Open; close / shut C -> Close; leave / keep C
     closed -> Close; remove X from S -> Pick from S; go to / find / look for X -> a mention only.
   - negated: "don't leave C open" -> Close; "don't close C" -> C must stay open; other negated commands
     are dropped.
   - speaker's wish: "I'd like / I want / I need / I'll need X on R" -> Put; the same without R -> Pick (hold
     it); "I'd like to <command>" -> the command; "I don't want X in S (any more)" -> Pick from S.
   - speaker's remark: "I'm done with X", "I left / lost X ...", "I can never find X ..." -> a mention of X
     (a later "it" can refer to it).
   - statement: "X should be / goes / belongs / needs to go / can go / should live / is / ends up ... on / in
     R" -> Put, including "should be kept in", "never seems to end up on"; "there is X on R" (also after
     "make sure") -> Put; "X is / should be shut / closed" -> Close; "... open" -> must be open.
   - "... time to <command>" / "... to <command>": the embedded command.
   - no verb at all, after a clause with one: "(and) the spray bottle on the counter", "(after that) the
     pot to the dining table" -> the same kind of Put; "the cup" after a Pick -> Pick.

5. Inside a clause, the words after the verb (or a statement's subject and predicate) are cut into an object
   phrase and prepositional phrases: target (on, onto, on top of, in, into, inside, to, over to, at, and "where
   ...", a place named by what is done there: "where I wash the dishes", read by the embedding), source
   (from, out of, off), landmark (next to, close to, near, beside, by, in front of, behind). A landmark
   attaches to the receptacle when it follows one (``near`` of a Put), otherwise to the object. A prepositional
   phrase that does not resolve to something that can hold objects is part of the object's description
   ("the thing I wear on my wrist", "something to make calls with"), not a receptacle. With pick verbs an
   "on / in" phrase is where the object is (source), not a target.
6. Pronouns: "it / them / this / that" in an object slot -> the last pickupable thing mentioned; with open /
   close / shut / "leave ... open" -> the last openable thing, and so is "the lid" / "the door" of such a verb;
   "in it", "inside", "there", "in there" -> the last
   receptacle mentioned other than the object; "itself" after a noun is emphasis. The head of a phrase is its
   first resolved noun unless another follows at once ("glass vase" -> vase).
7. A receptacle named by a broad word ("table") with modifiers or a landmark after it is read with them ("the
   little table by my bed" -> SideTable, "the low table in front of the couch" -> CoffeeTable;
   ``lexicon.EmbeddingMatcher.refine``); "the table" alone stays the dining table.
8. The parser keeps the hand state: "put X on R" emits Pick X first unless X is already in the hand, and a
   repeated "hold on to it" is not emitted twice. Where an object was said to be ("X from the shelf"), the Pick
   gets that ``source``.
9. Read with the clauses around them (from the held-out wordings' development half, ``bench.heldout``): a
   statement's subject names where the thing is, its predicate where it goes ("the rag in the hamper goes on the
   shelf"); a placement taken back at once said where the thing is ("there's a CD in the box; open the drawer
   and put it inside": Pick CD from Box); "in there" is never where the object comes from, nor "it" the
   container it goes into ("hide it in there"); "that" before more words is a determiner and after a noun a
   relative ("the thing that wakes me up"); a clause whose subject is the speaker is a remark ("so I can charge
   it there"); a description in a clause that asks for nothing is still a mention a later "it" refers to; "pull
   it open" / "push it shut" open and close; after "the cabinet next to the fridge", "it" is the cabinet. Then:
   a clause that is only a place says where the thing just named goes when it follows a request ("I need the
   knife out of the drawer and in the cup") or has a direction ("the salad head from the fridge, into the pot");
   between commas after a mention it says where the thing is ("my watch, also on the dresser, can go ..."), and
   a clause that begins with its predicate takes that thing as subject; in a mention the thing talked about is
   the last one, after where it lies ("I'm done with the disc that's sitting in the box; put it inside" puts
   the disc), and a described thing beside a named place is embedded on its own ("the whole green salad head
   from the fridge"); "X on R is dirty" says where X is; "at the end of", "at the foot of", "to the left of",
   "across from" are landmarks; the relative "that" after a place is no pronoun ("on my wrist that tells me
   ..."); a one-word description names something just mentioned when that is one of its words ("the pump soap
   ...; set the bottle on the toilet" is the soap bottle).
10. From the second round of held-out authors (c, d, e; their dev half only): a dash between words is a colon,
   and a place may come first ("toilet: the squirty cleaner from the bath", "couch for my laptop"); a bare place
   after something was said is where the thing of the clause before goes ("the cloth in the hamper, shelf pls":
   the place said before is where it was), unless the next clause begins with that thing's predicate; "it's in
   the box" after a request, and "X is (lying) in R" without a modal and not after once / when, say where the
   thing is (the Pick's source); "it's all sticky" asks nothing; "find me X" hands X over; past participles
   read as their verbs ("the novel ... left on the stand"), and a verb without its object acts on the thing just
   named ("that plate then put on the dresser"); a plain "on / in" place before a direction is where the thing
   is ("the candle on the toilet moved over into the tub"); "lift X up to R" puts it; in a clause without a
   verb, "the card that is in the box" says where the card is; the broad words box / clock / chair are read
   with their phrase ("my wrist clock" -> Watch); the nouns inside a description are not candidates for what
   it describes ("the thing I scrub the pans with" is no pan); a speaker's remark mentions the phrase it
   describes ("I look too much at the thing I call people with, so ... hide it").
11. Third round (the dev half of all five authors again): "in the drawer there's X" says where X is; a verbless
   "drawer shut after" / "lid open" is a state to leave a thing in, and a bare "shut" closes the last thing that
   opens (a bare "open" may name its thing later: "open, grab, close the drawer"); a place described by a clause
   of its own up to a stranded preposition is embedded whole, named things by their labels ("the thing the
   telly sits on" -> "the thing the television sits on" -> TVStand), and a stranded preposition ends no
   statement; a clause of only a source and a direction moves the thing just named ("the novel ..., off the
   shelf onto the stand"); a leading "to <verb> ..." clause is a purpose ("To keep the table clear, ..."); "open
   the place where we keep the milk cold" is described by its whole clause; "R should have X on it" puts X on
   R; a verb after a subject or a determiner inside a place-first piece ("shelf: the bar by the sink that I wash
   my hands with") is no request; a described thing beside a landmark ("the scrubby thing by the sink") is
   embedded on its own. With them the checker's Close rule and ``usage_bank`` (see ``checker``, ``lexicon``).
   ``RulePlanner.explain`` shows each clause's reading and each phrase's resolution; a plan with no sub-goal
   carries why (``unresolved_reason``).

Not covered: quantities and plurals as sets ("put all the apples away"), conditionals, self-corrections ("on
the desk... no, on the bed"), ordering words that contradict clause order ("before you put X, open C": the
checker only moves ``Open``), and descriptions the embedding cannot place (see ``lexicon``).

How far to trust the benchmark figures: the grammar's phrase lists were written while reading the task files'
instructions (not the generator's phrase tables), so its accuracy there is an optimistic, in-sample figure.
``tests/test_planning.py`` also runs a held-out set of instructions written independently of the task files.
"""

from __future__ import annotations

import re
import threading
from dataclasses import dataclass, field, replace

from hitmem_cli.vocabulary import CATEGORIES, can_place

from .lexicon import EmbeddingMatcher, Ent, candidates, content_words, match_at, words_of
from .types import Plan, PlannerError, SubGoal

# ---- verbs -------------------------------------------------------------------------------------------------------

PICK, TAKE, HOLD, PLACE, KEEP, LEAVE, OPEN, CLOSE, REMOVE, MENTION = (
    "pick", "take", "hold", "place", "keep", "leave", "open", "close", "remove", "mention")
_PICKING = (PICK, HOLD, REMOVE)

_VERB_BASES = {
    PICK: "pick grab fetch lift collect retrieve",
    TAKE: "take get bring carry hand pass give pull",
    HOLD: "hold",
    PLACE: "put place set move drop store stash return hang toss throw lay pop transfer relocate position tuck "
           "stick hide",
    KEEP: "keep",
    LEAVE: "leave",
    OPEN: "open",
    CLOSE: "close shut",
    REMOVE: "remove",
    MENTION: "find locate look search go head walk",
}
_DOUBLED = {"put", "set", "drop", "shut", "grab", "get", "pop"}  # putting, setting, ...


def _inflections(base: str) -> set[str]:
    forms = {base, base + ("es" if base.endswith(("s", "sh", "ch", "x")) else "s")}
    if base in _DOUBLED:
        forms.add(base + base[-1] + "ing")
    elif base.endswith("e") and not base.endswith("ee"):
        forms.add(base[:-1] + "ing")
    else:
        forms.add(base + "ing")
    return forms


VERBS: dict[str, str] = {form: cls for cls, bases in _VERB_BASES.items() for b in bases.split()
                         for form in _inflections(b)}
VERBS.update({"took": TAKE, "brought": TAKE, "carried": TAKE, "grabbed": PICK, "picked": PICK, "placed": PLACE,
              "moved": PLACE, "dropped": PLACE, "stored": PLACE, "taken": TAKE, "laid": PLACE, "tucked": PLACE,
              "hung": PLACE, "stashed": PLACE, "popped": PLACE, "returned": PLACE, "hidden": PLACE, "left": LEAVE,
              "kept": KEEP})  # past participles: "(and the novel ...) left on the stand"

# ---- fixed phrases -----------------------------------------------------------------------------------------------


def _seqs(text: str) -> list[tuple[str, ...]]:
    """'a b | c' -> [('a', 'b'), ('c',)], longest first."""
    out = [tuple(p.split()) for p in text.split("|") if p.strip()]
    return sorted(out, key=len, reverse=True)


_ROOMS = "kitchen|bathroom|bedroom|living room|dining room|hallway|hall|house|lounge|office|garage|laundry room|" \
         "nursery|den|guest room|master bedroom"
_ROOM_PHRASES = _seqs("|".join(f"{p} {d} {r}" for p in ("in", "of", "from") for d in ("the", "my", "our")
                               for r in _ROOMS.split("|")) + "|at home|in here")
_FILLERS = _seqs(
    "please|kindly|for me|for us|too|as well|for now|for a while|for later|later|afterwards|afterward|again|"
    "right away|right now|now|soon|any more|anymore|when you are done|when you are finished|once you are done|"
    "when you have a moment|when you get a chance|behind you|if you can|if you could|if possible|thanks|thank you|"
    "first|firstly|at once|somewhere|all over the place|in the morning|in the evening|in the afternoon|"
    "at night|tonight|today|tomorrow|for me please|by yourself|yourself|for good|anyway|though|actually|pls|plz|"
    "thx|cheers|"
    "take care of that|take care of it|take care of this|take care of them|see to that|see to it|"
    "deal with that|deal with it|handle that|handle it|sort that out|sort it out")
_PREFIXES = _seqs(
    "and|then|next|finally|lastly|also|so|after that|now|once|before|when|after|while|first|second|third|"
    "could you|can you|would you|will you|would you mind|do you mind|could you please|can you please|"
    "i would like you to|i want you to|i need you to|i would love you to|i would like for you to|"
    "i would appreciate it if you could|i would appreciate it if you would|i would be grateful if you would|"
    "i would be grateful if you could|would you be so kind as to|could you be so kind as to|"
    "you can|you could|you should|you will have to|you will need to|you have to|you need to|you must|you may|"
    "go ahead and|remember to|be sure to|make sure to|try to|do not forget to|help me|let us|just|simply|"
    "make sure that|make sure|ensure that|ensure|see that|check that|please|kindly|okay|ok|alright|well|hey")
_WANT = _seqs("i would like|i would love|i would prefer|i want|i need|i will need|i would need|i would want|"
              "we need|we want|i am going to need|i will want|i will be needing|i wish|let us have")
_UNWANT = _seqs("i do not want|i would not want|i no longer want|i do not need|i do not like|i would rather not have")
_REMARK = _seqs("i am done with|i am finished with|i have finished with|i am done using|i left|i have left|"
                "i lost|i have lost|i misplaced|i have misplaced|i can not find|i can never find|i never find|"
                "i can not seem to find|i could not find|i dropped|where is|where are|have you seen|"
                "i am looking for|i was using|i used")
_EXIST = _seqs("there is|there are|there is always|there should be|there will be|there is a|there is an")
_EXIST_LONGEST_FIRST = sorted(_EXIST, key=len, reverse=True)
_MODALS = ("should", "must", "can", "could", "will", "would", "may", "might", "ought to", "needs to", "need to",
           "has to", "have to", "is to", "is going to", "seems to", "seem to", "never seems to", "always seems to",
           "is supposed to", "are supposed to", "should always", "must always", "should really", "should probably")
_PRED_BASES = ("be", "be kept", "be put", "be placed", "be stored", "be left", "be moved", "be set", "be returned",
               "be back", "go", "go back", "live", "stay", "sit", "rest", "end up", "belong", "remain")
_PREDICATES = _seqs("|".join(f"{m} {b}" for m in _MODALS for b in _PRED_BASES)
                    + "|goes|belongs|lives|stays|sits|rests|ends up|remains|is|are|is kept|are kept|goes back")
_LEADING_PREDICATES = [p for p in _PREDICATES if p not in _seqs("is|are")]  # a clause may begin with these
_DESCRIBING_VERBS = {"is", "are", "looks", "seems"}  # ... before a last word that describes the thing ("is dirty")
_TOWARDS = _seqs("into|onto|over to|to|on top of")  # prepositions of direction: where a thing goes
_PREPS: list[tuple[tuple[str, ...], str]] = sorted(
    [(tuple(p.split()), kind) for kind, ps in (
        ("target", "on top of|over to|onto|into|inside of|inside|in|on|to|at|upon|within|where|along"),
        ("source", "out of|off of|from|off"),
        ("near", "next to|close to|in front of|beside|besides|near|nearby|by|alongside|behind|at the end of|"
                 "at the foot of|at the side of|to the left of|to the right of|across from|opposite"),
    ) for p in ps.split("|")], key=lambda x: len(x[0]), reverse=True)
_IN_HAND = _seqs("in hand|in your hand|in your hands|in hands|in my hand|in the hand|on hand")
_STATES = {"open": "open", "opened": "open", "closed": "closed", "shut": "closed"}
_PARTICLES = {"up", "down", "away", "back", "over", "out", "around"}
_PRONOUNS = {"it", "them", "this", "that", "one"}
_SPEAKERS = {"i", "we"}
_GENERIC = {"thing", "things", "something", "stuff", "anything"}
_LOCATIVE = _seqs("that is|which is|that are|which are|that is sitting|that is lying|sitting|lying|that sits|"
                  "that lies|that was|which was")
_NUDGES = {"pull", "pulls", "push", "pushes"}
_SUBJECTS = _SPEAKERS | {"you"}  # the subject of a description's own clause: "the thing I scrub the pans with"
_PLAIN_PLACES = (("in",), ("on",), ("at",))  # where a thing is, not where it goes ("into", "onto", "to")
_AUX = {"would", "will", "want", "need", "like", "am", "are", "have", "do", "can", "could", "should", "must"}
_NOW = {"lying", "sitting", "still", "now", "currently", "already", "standing"}  # "is (still) lying on ..."
_PREV = "<prev>"  # the object of the clause before: "the CD in the box, (up) on the shelf" moves the CD
_CONDITIONS = {"once", "when", "after", "before", "while", "until", "if"}  # "once it is on the table, ..."
_OPENERS = {"the", "my", "our", "your", "a", "an", "something", "some"}  # where a noun phrase may begin
_NOUN_BEFORE = _SUBJECTS | _OPENERS  # a verb's word after these is the description's verb or a noun ("my hands")
_RELATIVE = {"that", "one"}  # after another word: "the thing that wakes me up", "the plain one", not a reference
_PLACE_PRONOUNS = {"there", "here"}
_NOT_STATES = _PLACE_PRONOUNS | _PARTICLES | {"inside", "in", "on"}  # "is ..." words that describe no thing
_PARTS = {"lid", "door", "doors", "flap", "cover"}  # "close the lid": a part of the last thing that opens
_SPLIT_WORDS = _seqs("and|then|so|but|after that|finally|lastly|next|afterwards")
_PUNCT = set(",.;:!?")
_SUBORDINATE = {"when", "where", "because", "so", "if", "while", "since", "until", "whenever", "as"}

_CONTRACTIONS = [(r"\bwon't\b", "will not"), (r"\bcan't\b", "can not"), (r"\bcannot\b", "can not"),
                 (r"\bshan't\b", "shall not"), (r"n't\b", " not"), (r"\blet's\b", "let us"),
                 (r"\b(it|there|that|what|where|here|he|she|who)'s\b", r"\1 is"), (r"'d\b", " would"),
                 (r"'ll\b", " will"), (r"'re\b", " are"), (r"'m\b", " am"), (r"'ve\b", " have"), (r"'s\b", "")]
_TOKEN = re.compile(r"[a-z0-9]+|[,.;:!?]")


def normalize(text: str) -> list[str]:
    """Lower-case words and punctuation marks, contractions expanded."""
    t = text.lower().replace("\u2019", "'").replace("\u2018", "'").replace("`", "'")
    t = re.sub(r"(\w)-(\w)", r"\1 \2", t)
    t = re.sub(r"\s[-\u2013\u2014]+\s", " : ", t)  # a dash between words is a colon: "shelf - the cloth"
    for pat, rep in _CONTRACTIONS:
        t = re.sub(pat, rep, t)
    return _TOKEN.findall(t.replace("'", " "))


def tag(words: list[str]) -> list:
    """Words with category phrases replaced by ``Ent`` (longest match and the compound rule)."""
    out: list = []
    i = 0
    while i < len(words):
        m = match_at(words, i) if words[i] not in _PUNCT else None
        if m is not None:
            out.append(Ent(m[0], " ".join(words[i:m[1]]), "lexicon"))
            i = m[1]
        else:
            out.append(words[i])
            i += 1
    return out


def _starts(items: list, i: int, seq: tuple[str, ...]) -> bool:
    return (i + len(seq) <= len(items)
            and all(isinstance(items[i + k], str) and items[i + k] == w for k, w in enumerate(seq)))


def _remove(items: list, seqs: list[tuple[str, ...]]) -> list:
    out, i = [], 0
    while i < len(items):
        hit = next((s for s in seqs if _starts(items, i, s)), None)
        if hit is not None:
            i += len(hit)
        else:
            out.append(items[i])
            i += 1
    return out


def _strip_prefixes(items: list) -> list:
    changed = True
    while changed and items:
        changed = False
        for s in _PREFIXES:
            if _starts(items, 0, s) and len(items) > len(s):
                items = items[len(s):]
                changed = True
                break
    return items


def _text(items: list, labels: bool = False) -> str:
    """The words of ``items``; ``labels``: a named thing by its category's label ("telly" -> "television")."""
    return " ".join((CATEGORIES[x.cat].text if labels else x.text) if isinstance(x, Ent) else x for x in items)


def _place_first(items: list) -> list:
    """Where first, what second: "toilet: the squirty cleaner from the bath", "couch for my laptop" ->
    "the squirty cleaner from the bath to the toilet", "my laptop to the couch". Only a piece that names no
    place of its own is turned ("drawer - soap bar out of it and onto the toilet" keeps the drawer as a topic)."""
    out, i = [], 0
    while i < len(items):
        x = items[i]
        starts = not out or isinstance(out[-1], str) and out[-1] in _PUNCT
        if starts and isinstance(x, Ent) and _holds(x.cat) and i + 1 < len(items) \
                and (items[i + 1] == ":" or items[i + 1] == "for" and not _is_pickupable(x.cat)):
            end = next((k for k in range(i + 2, len(items)) if isinstance(items[k], str)
                        and (items[k] in _PUNCT or items[k] in ("and", "then"))), len(items))
            piece = items[i + 2:end]
            segs = _segments(piece)
            if piece and not any(g.kind == "target" and not _located(segs[k].items) or _pronoun(g.items)
                                 for k, g in enumerate(segs[1:])) \
                    and not any(isinstance(w, str) and w in VERBS and not (k and piece[k - 1] in _NOUN_BEFORE)
                                for k, w in enumerate(piece)):  # in "... the sink i wash my hands at", no request
                out += [*piece, "to", x]
                i = end
                continue
        out.append(x)
        i += 1
    return out


def split_clauses(items: list) -> list[list]:
    clauses, cur, i = [], [], 0
    while i < len(items):
        x = items[i]
        if isinstance(x, str) and x in _PUNCT:
            clauses.append(cur)
            cur, i = [], i + 1
            continue
        hit = next((s for s in _SPLIT_WORDS if _starts(items, i, s)), None)
        if hit == ("next",) and _starts(items, i + 1, ("to",)):
            hit = None
        if hit is not None:
            clauses.append(cur)
            cur, i = [], i + len(hit)
            continue
        cur.append(x)
        i += 1
    clauses.append(cur)
    return [c for c in clauses if c]


# ---- clause analysis ---------------------------------------------------------------------------------------------


@dataclass
class _Seg:
    kind: str | None  # None (the object phrase), target, source, near
    prep: tuple[str, ...]
    items: list = field(default_factory=list)


def _segments(items: list) -> list[_Seg]:
    segs = [_Seg(None, ())]
    i = 0
    while i < len(items):
        x = items[i]
        hit = None
        if isinstance(x, str):
            hit = next(((p, k) for p, k in _PREPS if _starts(items, i, p)), None)
        if hit is not None:
            segs.append(_Seg(hit[1], hit[0]))
            i += len(hit[0])
            continue
        if isinstance(x, str) and x in _PARTICLES:
            i += 1
            continue
        segs[-1].items.append(x)
        i += 1
    return segs


def _head(items: list, ok=None) -> Ent | None:
    """The phrase's head noun: the first entity (of the wanted kind), or the next one when two are adjacent."""
    for k, x in enumerate(items):
        if isinstance(x, Ent) and (ok is None or ok(x.cat)):
            while k + 1 < len(items) and isinstance(items[k + 1], Ent) and (ok is None or ok(items[k + 1].cat)):
                k += 1
            return items[k]
    return None


def _determiner(items: list, k: int) -> bool:
    """"that" / "this" before more words of the phrase: "that little stone figure", not "put that there"."""
    return items[k] in ("that", "this") and any(x not in ("one", *_PUNCT) for x in items[k + 1:])


def _pronoun(items: list, extra=frozenset()) -> str | None:
    """The phrase's pronoun ("put it on ...", "that one"), not the relative "that" of "the thing that wakes me up"
    nor the determiner of "that little figure"; ``extra``: more words that count ("the lid")."""
    return next((x for k, x in enumerate(items) if isinstance(x, str) and (x in _PRONOUNS or x in extra)
                 and (k == 0 or x not in _RELATIVE) and not _determiner(items, k)), None)


def _located(items: list, relative: bool = False) -> bool:
    """The object phrase ends by saying where the thing is, so the next place is its source: "the statue that's
    on the dresser (up on the shelf)", "the cup sitting on the table"; ``relative``: only by a relative clause
    ("the card that is (in the box)", which never says where a thing should go, while "I'd like the box sitting
    on the table" can)."""
    return any(_starts(items, len(items) - len(s), s) for s in _LOCATIVE if len(items) >= len(s)
               and (not relative or s[0] in ("that", "which")))


def _generic_head(items: list) -> bool:
    """A generic noun ("thing", "something") comes before the first named one: "the scrubby thing I wash the pans
    with" is described, and the pans only describe it."""
    for k, x in enumerate(items):
        if isinstance(x, Ent):
            return False
        if x in _GENERIC or k and x in _SUBJECTS and k + 1 < len(items) and items[k + 1] not in _AUX:
            return True  # "the little shaker I season my eggs with", not "for my bath I would like the candle"
    return False


def _cut_subordinate(items: list) -> list:
    for k, x in enumerate(items):
        if isinstance(x, str) and x in _SUBORDINATE and k:
            return items[:k]
    return items


def _is_pickupable(c: str) -> bool:
    return CATEGORIES[c].pickupable


def _is_openable(c: str) -> bool:
    return CATEGORIES[c].openable


def _holds(c: str) -> bool:
    return bool(CATEGORIES[c].receptacle)


@dataclass
class Reading:
    """What one clause asks for, before pronouns and the hand state turn it into sub-goals."""

    act: str  # pick, put, open, close, ensure_open, mention
    obj: Ent | str | None = None  # an Ent, a pronoun string, or None
    obj_text: str = ""  # the unresolved object phrase, for the embedding fallback
    target: Ent | str | None = None
    source: Ent | None = None
    obj_near: Ent | None = None
    target_near: Ent | None = None
    others: list = field(default_factory=list)  # entities mentioned in passing


class RulePlanner:
    """Offline, deterministic instruction parser (module docstring: the grammar). ``plan(text) -> Plan``.

    ``encoder``: the text encoder for the embedding fallback (the shared MiniLM when None, loaded on first use);
    ``use_embeddings=False`` turns the fallback off (lexicon only).
    """

    name = "rule"

    def __init__(self, encoder=None, *, use_embeddings: bool = True):
        self.use_embeddings = use_embeddings
        self.matcher = EmbeddingMatcher(encoder)
        self._local = threading.local()  # the trace of the instruction being read (one per thread)

    # -- public ------------------------------------------------------------------------------------------------

    def plan(self, instruction: str, *, task=None) -> Plan:
        """Parse ``instruction`` into sub-goals (unchecked; ``checker.check_plan`` places Opens and validates).
        No sub-goal at all is a plan with ``error`` set to why: the phrases that resolved to nothing."""
        ex = self.explain(instruction)
        plan = Plan(self._emit(ex["readings"]), planner=self.name,
                    raw=" | ".join(self._describe(r) for r in ex["readings"]))
        if not plan.subgoals:
            plan.error = "rule planner: no sub-goal: " + unresolved_reason(ex)
        return plan

    def explain(self, instruction: str) -> dict:
        """How ``instruction`` is read: ``{"readings": [Reading], "clauses": [{"text", "read"}] (each clause and
        what it was read as, "" for nothing), "phrases": [Ent] (every noun phrase resolved, by the lexicon or the
        embedding, with its cosine), "unresolved": [{"phrase", "slot", "best", "score"}] (each phrase the
        embedding fallback turned down, with its best candidate)}``."""
        if not isinstance(instruction, str) or not instruction.strip():
            raise PlannerError("rule planner: empty instruction")
        self._local.unresolved = unresolved = []
        clauses: list[dict] = []
        readings = self.readings(instruction, clauses)
        phrases: list[Ent] = []
        for r in readings:
            for e in (r.obj, r.target, r.source, r.obj_near, r.target_near, *r.others):
                if isinstance(e, Ent) and e not in phrases:
                    phrases.append(e)
        return {"readings": readings, "clauses": clauses, "phrases": phrases, "unresolved": unresolved}

    def readings(self, instruction: str, clauses: list | None = None) -> list[Reading]:
        """The clause-level reading of an instruction (what ``plan`` turns into sub-goals); ``clauses``, when
        given, gets each clause's text and what it was read as."""
        items = tag(normalize(instruction))
        items = _remove(items, _ROOM_PHRASES)
        items = _remove(items, _FILLERS)
        out: list[Reading] = []
        prev: str | None = None
        pieces = split_clauses(_place_first(items))
        stripped = [_strip_prefixes(c) for c in pieces]
        for n, clause in enumerate(stripped):
            after = stripped[n + 1] if n + 1 < len(stripped) else []
            clause = [x for k, x in enumerate(clause)  # "the box itself": emphasis
                      if not (x == "itself" and k and isinstance(clause[k - 1], Ent))]
            got = self._clause(clause, prev, condition=bool(pieces[n]) and pieces[n][0] in _CONDITIONS,
                               said=bool(out),
                               # the next clause gives the thing a place of its own: "my watch, also on the
                               # dresser, can go on ..."
                               placed_next=any(_starts(after, 0, p) for p in _LEADING_PREDICATES))
            if clauses is not None and clause:
                clauses.append({"text": _text(clause), "read": " ; ".join(self._describe(r) for r in got)})
            for r in got:
                out.append(r)
                if r.act != "mention":
                    prev = r.act
        return out

    # -- clause forms ------------------------------------------------------------------------------------------

    def _clause(self, c: list, prev: str | None, *, condition: bool = False, said: bool = False,
                placed_next: bool = False) -> list[Reading]:
        """One clause's reading. ``prev``: the last act read before it; ``condition``: it began with "once" /
        "when" ...; ``said``: something was read before it; ``placed_next``: the next clause begins with a
        predicate (``_verbless``)."""
        if not c:
            return []
        first = c[0] if isinstance(c[0], str) else None
        if not condition and c[:2] in (["it", "is"], ["they", "are"]) and self._state_of(c) is None \
                and not any(isinstance(x, str) and (x in VERBS or x in ("to", "going", "supposed", "meant"))
                            for x in c[2:]):
            # "bring me the card I pay with, it's in the box": where the thing is, not a placement (after "once"
            # it is one: "once the salt is on the table, ..."); "it's out of my way", "it's all sticky": nothing
            segs = _segments(c[2:])
            place = next((h for g in segs[1:] if (h := _head(g.items, _holds)) is not None), None)
            return [Reading("locate", obj="it", source=place)] if place is not None else []
        if first in ("in", "on", "inside") and (there := next(((k, e) for k in range(2, len(c))
                                                               for e in _EXIST_LONGEST_FIRST if _starts(c, k, e)),
                                                              None)) is not None:
            # "in the drawer there's the pump hand wash": where the thing is, as "the soap is in the drawer"
            k, e = there
            place = _head(c[1:k], _holds)
            rest = c[k + len(e):]
            thing = _head(rest, _is_pickupable) or self._embed(_text(rest), "object")
            if place is not None and thing is not None and thing.cat != place.cat:
                return [Reading("locate", obj=thing, source=place)]
        if first in _NUDGES and (state := self._state_of(c[1:])) is not None:  # "pull it open", "push it shut"
            return [self._state_reading(OPEN if state == "open" else CLOSE, c[1:])]
        if first == "to" and len(c) > 1 and isinstance(c[1], str) and c[1] in VERBS:
            return self._mention(c)  # "To keep the coffee table tidy, ...": why, not what
        if first in VERBS:
            return self._imperative(VERBS[first], c[1:])
        if _starts(c, 0, ("do", "not")) or first in ("never", "not"):
            rest = c[2:] if first == "do" else c[1:]
            rest = _strip_prefixes(rest)
            if rest and isinstance(rest[0], str) and rest[0] in VERBS:
                return self._negated(VERBS[rest[0]], rest[1:])
            return self._mention(c)
        for seqs, kind in ((_UNWANT, "unwant"), (_WANT, "want"), (_REMARK, "remark"), (_EXIST, "exist")):
            hit = next((s for s in seqs if _starts(c, 0, s)), None)
            if hit is None:
                continue
            rest = c[len(hit):]
            if kind == "unwant":
                return self._roles(REMOVE, rest)
            if kind == "want":
                if rest and rest[0] == "to":  # "I'd like to <command>"; anything else is only a mention
                    sub = _strip_prefixes(rest[1:])
                    if sub and isinstance(sub[0], str) and sub[0] in VERBS:
                        return self._imperative(VERBS[sub[0]], sub[1:]) or self._mention(rest)
                    return self._mention(rest)
                return self._roles(PLACE, rest, hold_if_no_target=True)
            if kind == "remark":
                return self._mention(_cut_subordinate(rest), embed=True)
            return self._roles(PLACE, rest)
        if any(_starts(c, 0, p) for p in _LEADING_PREDICATES):
            # a predicate whose subject came before a comma: "my wristwatch, also on the dresser, can go on the
            # footstool", "the card I shop with, which is in there, should go on the side table"
            c = ["it", *c]
        k = next((k for k in range(1, len(c) - 3) if c[k] in _MODALS and c[k + 1] in ("have", "get")
                  and c[-1] == "it" and c[-2] in ("on", "in", "inside")), None)
        if k is not None and _head(c[:k], _holds) is not None:
            # "the little table next to my bed should have the box on it": the box goes on that table
            return self._roles(PLACE, [*c[k + 2:-2], c[-2], *c[:k]], only_if_target=True)
        stmt = self._statement(c, condition)
        if stmt is not None:
            return stmt
        for k in range(len(c) - 1):
            if c[k] == "to" and isinstance(c[k + 1], str) and c[k + 1] in VERBS:
                sub = self._imperative(VERBS[c[k + 1]], c[k + 2:])
                if sub:
                    return sub
        if first in _SPEAKERS:  # "(so) I can charge it there": the speaker's remark, not a continuation
            return self._phrase_mention(c[1:]) or self._mention(c)  # "I look at the thing I call people with"
        return self._verbless(c, prev, said, placed_next)

    def _imperative(self, cls: str, rest: list) -> list[Reading]:
        if rest and rest[0] in ("me", "us") and len(rest) > 1:  # "find me the block", "bring us the cups"
            rest = rest[1:]
            if cls == MENTION:  # "find me the card": for me to have, as "get me" is
                cls = TAKE
        if cls == KEEP and rest and rest[0] in ("holding", "hold"):
            cls, rest = HOLD, rest[1:]
        if cls == HOLD:
            for s in (("on", "to"), ("onto",), ("on",)):
                if _starts(rest, 0, s):
                    rest = rest[len(s):]
                    break
        if cls == PICK and rest and rest[0] == "up":
            rest = rest[1:]
        segs = _segments(rest)
        if cls == PICK and any(g.kind == "target" and g.prep in _TOWARDS and _head(g.items, _holds) for g in segs[1:]):
            cls = TAKE  # "lift the vase from the dresser up to the shelf" puts it there
        if cls == MENTION:
            if rest and rest[0] in ("to", "for", "at"):  # go to X, look for X, look at X
                rest = rest[1:]
            return self._mention(_cut_subordinate(rest), embed=True)
        if cls in (OPEN, CLOSE):
            return [self._state_reading(cls, rest)]
        if cls in (PLACE, LEAVE, KEEP) and not segs[0].items and any(g.kind == "target" for g in segs[1:]):
            # "(that plate then) put on the dresser", "(the novel ...) left on the stand": the thing just named
            return self._on_topic(cls, rest)
        return self._roles(cls, rest)

    def _on_topic(self, cls: str, items: list) -> list[Reading]:
        """``items`` (only a verb's places) acting on the thing of the clause before (``_PREV``)."""
        got = self._roles(cls, ["it", *items], only_if_target=True)
        for r in got:
            r.obj = _PREV if r.obj == "it" else r.obj
        return got

    def _negated(self, cls: str, rest: list) -> list[Reading]:
        if cls in (LEAVE, KEEP):
            state = self._state_of(rest)
            if state == "open":
                return [self._state_reading(CLOSE, rest)]
            if state == "closed":
                return [self._state_reading("ensure_open", rest)]
        if cls == CLOSE:
            return [self._state_reading("ensure_open", rest)]
        return self._mention(rest)

    def _statement(self, c: list, condition: bool = False) -> list[Reading] | None:
        for k in range(1, len(c)):
            hit = next((s for s in _PREDICATES if _starts(c, k, s)), None)
            if hit is None or c[k - 1] in ("that", "which", "who"):  # "the watch that's in the box should go ..."
                continue
            subject, pred = c[:k], c[k + len(hit):]
            if pred and not any(g.items for g in _segments(pred)):  # "my watch on the thing the telly sits on":
                continue  # a stranded preposition ends a description, not a statement
            if hit in (("is",), ("are",)) and not condition:
                # "my watch is in the box(, leave it on the armchair)": where the thing is now (after "once" it is
                # the goal: "once the salt is on the table, ...")
                while pred and isinstance(pred[0], str) and pred[0] in _NOW:
                    pred = pred[1:]
                segs = _segments(pred)
                place = next((h for g in segs[1:] if g.kind == "target" and (h := _head(g.items, _holds))), None)
                thing = _head(subject, _is_pickupable)
                if not segs[0].items and place is not None and thing is not None and thing.cat != place.cat:
                    return [Reading("locate", obj=thing, source=place)]
            if pred and isinstance(pred[0], str) and pred[0] in _STATES:  # "it is shut", "the box should be open"
                return [self._state_reading(CLOSE if _STATES[pred[0]] == "closed" else "ensure_open", subject)]
            segs = _segments(pred)
            if (not segs[0].items or all(isinstance(x, str) and x in _PLACE_PRONOUNS for x in segs[0].items)) \
                    and (len(segs) > 1 or segs[0].items):
                # the subject's "on / in" phrase is where the thing is now: "the rag in the hamper goes on the shelf"
                return self._roles(PLACE, subject + pred, subject_segs=len(_segments(subject)))
        return None

    def _verbless(self, c: list, prev: str | None, said: bool = False, placed_next: bool = False) -> list[Reading]:
        """A clause without a verb. A continuation ("and the spray bottle on the counter") borrows the previous
        clause's verb; without one, only lexicon nouns count ("make a few calls on the bed" is not a placement)."""
        words = [x for x in c if not (isinstance(x, str) and x in _OPENERS)]
        state = self._state_of(c)
        if state is not None and all(_is_openable(x.cat) for x in c if isinstance(x, Ent)) \
                and (any(isinstance(x, Ent) for x in c) or _pronoun(c, _PARTS)):
            # "drawer closed after pls", "lid open then shut again": the state the thing is to be left in
            return [self._state_reading(CLOSE if state == "closed" else OPEN, c)]
        if len(words) == 1 and isinstance(words[0], Ent) and _holds(words[0].cat) and not _is_pickupable(words[0].cat) \
                and said:
            # a bare place after something was said: "the cloth in the hamper, shelf please"; "my phone's on the
            # footstool, dresser" (the place said before is where it was: the emitter takes that placement back)
            return [Reading("put", obj=_PREV, target=words[0])]
        segs = _segments(c)
        if not segs[0].items and len(segs) > 2 and segs[1].kind == "source" \
                and any(g.kind == "target" and g.prep in _TOWARDS for g in segs[2:]):
            return self._on_topic(PLACE, c)  # "(the novel ...,) off the shelf onto the stand"
        if not segs[0].items and len(segs) > 1 and segs[1].kind == "target" \
                and (segs[1].prep in _TOWARDS or segs[1].prep != ("where",) and (
                    prev is not None or said and not placed_next)):
            # only a place to go, after a request or said with a direction: "I need the knife out of the drawer and
            # in the cup", "the salad head from the fridge, into the pot" put that thing there; after a mention,
            # "my wristwatch, also on the dresser, ..." says where it is
            return self._on_topic(PLACE, c)
        if len(c) > 2 and c[-2] in _DESCRIBING_VERBS and isinstance(c[-1], str) and c[-1] not in _NOT_STATES:
            return self._mention(c, embed=True)  # "the fork on my plate is dirty" says where the fork is
        towards = any(g.kind == "target" and g.prep in _TOWARDS for g in segs[1:])
        got = self._roles(PLACE, c, only_if_target=True, embed_object=prev is not None or towards, verbless=True)
        if got:
            return got
        if prev == "pick":
            ent = _head(c, _is_pickupable)
            if ent is not None and len([x for x in c if isinstance(x, Ent)]) == 1:
                return [Reading("pick", obj=ent)]
        # a description that is no request is still a mention a later "it" refers to: "kids keep stealing the
        # thing I change channels with, so open the box and hide it in there" (from where its phrase begins)
        return self._phrase_mention(_cut_subordinate(c)) or self._mention(c, embed=True)

    def _phrase_mention(self, c: list) -> list[Reading]:
        """The first noun phrase of ``c`` that resolves (from where a phrase may begin, leftmost first), as a
        mention."""
        for k in (k for k, x in enumerate(c) if x in _OPENERS or k == 0 and isinstance(x, Ent)):
            got = self._mention(c[k:], embed=True)
            if got:
                return got
        return []

    def _mention(self, items: list, embed: bool = False) -> list[Reading]:
        items = [x for x in items if not (isinstance(x, str) and x in _PUNCT)]
        ents = [x for x in items if isinstance(x, Ent)]
        segs = _segments(items)
        head = _head(segs[0].items, _is_pickupable)
        if head is None and embed and segs[0].items and not any(isinstance(x, Ent) for x in segs[0].items) \
                and any(g.kind in ("target", "source", "near") and (h := _head(g.items)) is not None
                        and _holds(h.cat) for g in segs[1:]):
            # a described thing and the named place it is in or by: "the whole green salad head from the fridge"
            # mentions the lettuce ("the thing I wear on my wrist" is described by all its words: below)
            head = self._embed(_text(segs[0].items), "object")
            if head is not None:
                ents.append(head)
        if ents:
            # the thing talked about is the last mention, after the places that say where it is: in "I'm done
            # with that music disc that's sitting in the box", a later "it" is the disc
            if head is not None:
                ents = [e for e in ents if e is not head] + [head]
            return [Reading("mention", others=ents)]
        if embed:
            ent = self._embed(_text(items), "object")
            if ent is not None:
                return [Reading("mention", others=[ent])]
        return []

    # -- roles -------------------------------------------------------------------------------------------------

    @staticmethod
    def _state_of(items: list) -> str | None:
        for x in items:
            if isinstance(x, str) and x in _STATES:
                return _STATES[x]
        return None

    def _state_reading(self, act: str, items: list) -> Reading:
        items = [x for x in items if not (isinstance(x, str) and x in _STATES)]
        ent = _head(items, _is_openable)
        if ent is not None:
            ent = self._refine_words(ent, items)  # "open the big cold box for food"
        if ent is None:
            segs = _segments(items)
            pron = _pronoun(segs[0].items, _PARTS)
            text = _text(segs[0].items)
            if not content_words(text):  # "open the place where we keep the milk cold": described by the rest
                text = _text(items)
            obj = pron if pron is not None else self._embed(text, "openable")
            return Reading(act, obj=obj, obj_text=text)
        return Reading(act, obj=ent)

    def _roles(self, cls: str, items: list, *, hold_if_no_target: bool = False, only_if_target: bool = False,
               embed_object: bool = True, subject_segs: int = 0, verbless: bool = False) -> list[Reading]:
        """Read object / target / source / landmarks from a clause's words (see the module docstring, point 5).

        A receptacle or source found only by the embedding must be able to hold the object; when it cannot
        ("the thing I wear on my wrist" -> wrist ~ Mug), that phrase is re-read as part of the object's
        description and the clause is read again. The first ``subject_segs`` segments are a statement's subject:
        a place named there is a source, not a target. ``verbless``: a clause without a verb, where "the card that
        is in the box" says only where the card is (with a verb, "leave the mug that's on the desk" puts it there).
        """
        items = list(items)
        hold = False
        if any(_starts(items, k, s) for k in range(len(items)) for s in _IN_HAND):
            items, hold = _remove(items, _IN_HAND), True
        place_pron = None
        while items and isinstance(items[-1], str) and items[-1] in _PLACE_PRONOUNS | {"in", "inside"}:
            place_pron = items.pop()
        state = self._state_of(items) if cls in (LEAVE, KEEP) else None
        if state is not None:
            return [self._state_reading(CLOSE if state == "closed" else "ensure_open", items)]
        segs = _segments(items)
        describe: set[int] = set()
        while True:
            r, doubtful = self._read_roles(cls, segs, describe, place_pron, embed_object, subject_segs, verbless)
            if doubtful is None:
                break
            describe.add(doubtful)
        if r is None:
            return [] if only_if_target else self._mention(items)
        if only_if_target and r.target is None:
            return []
        if cls in (PLACE, KEEP, LEAVE, TAKE) and r.target is not None and not hold:
            r.act = "put"
        elif cls in (PLACE, KEEP, LEAVE) and not hold and not hold_if_no_target:
            r.act = "put"  # "put the book away": a placement whose receptacle is not said (only the Pick is emitted)
        else:
            r.act = "pick"
        if cls == REMOVE and r.source is None and isinstance(r.target, Ent):
            r.source = r.target
        if r.act != "put":
            r.target = None
        return [r]

    def _read_roles(self, cls: str, segs: list[_Seg], describe: set[int], place_pron: str | None,
                    embed_object: bool, subject_segs: int = 0, verbless: bool = False
                    ) -> tuple[Reading | None, int | None]:
        """One reading: (Reading, or None without an object; index of a doubtful embedded role, or None)."""
        obj_items = list(segs[0].items)
        target = source = obj_near = target_near = None
        # "the candle on the toilet moved over into the tub": a plain "on / in" place before a direction is where
        # the thing is
        towards = next((k for k, g in enumerate(segs) if k and g.kind == "target" and g.prep in _TOWARDS
                        and _head(g.items, _holds) is not None), None)  # not "(up on the shelf) to dry"
        embedded: dict[str, int] = {}  # role -> segment index, for roles the embedding found
        last_role = "object"
        for k, seg in enumerate(segs[1:], start=1):
            kind = seg.kind
            if kind == "target" and (cls in _PICKING or (cls == TAKE and seg.prep in _PLAIN_PLACES)
                                     or k < subject_segs and seg.prep != ("where",)
                                     or k == 1 and verbless and _located(obj_items, relative=True)
                                     or k == 1 and _located(obj_items) and any(g.kind == "target" for g in segs[2:])):
                kind = "source"
            if kind == "target" and towards is not None and k < towards and seg.prep in _PLAIN_PLACES:
                kind = "source"
            if k in describe:
                kind = "describe"
            head = _head(seg.items)
            pron = _pronoun(seg.items, _PLACE_PRONOUNS)  # not the relative "that" of "on my wrist that tells ..."
            if kind in ("target", "source"):
                res = None
                described = None  # the words the embedding reads this place from
                if seg.prep == ("where",):  # "where I wash the dishes": the place by what is done there
                    described = _text([*seg.prep, *seg.items]) if kind == "target" else None
                elif head is not None and not _holds(head.cat) and _generic_head(seg.items):
                    # a place described by a clause of its own, up to a stranded preposition: "the thing the
                    # telly sits on" is no television (named by its label: MiniLM knows "television", not "telly")
                    tail = segs[k + 1].prep if k + 1 < len(segs) and not segs[k + 1].items else ()
                    described = _text([*seg.items, *tail], labels=True)
                elif head is not None and _holds(head.cat):
                    res = self._refine(head, seg, segs[k + 1] if k + 1 < len(segs) else None)
                elif head is None and pron is not None:
                    res = "it-place"
                elif head is None and not seg.items and seg.prep == ("inside",) and k == len(segs) - 1:
                    res = "it-place"
                elif head is None and seg.items:
                    described = _text(seg.items)
                if described is not None:
                    res = self._embed(described, "receptacle" if kind == "target" else "source")
                    if res is not None:
                        embedded[kind] = k
                if res is not None and kind == "target" and target is None:
                    target, last_role = res, "target"
                    continue
                if res is not None and kind == "source" and source is None:
                    source, last_role = (res if isinstance(res, Ent) else None), "source"
                    continue
            elif kind == "near":
                near = head or (self._embed(_text(seg.items), "landmark") if seg.items else None)
                if near is not None:
                    if last_role == "target":
                        target_near = target_near or near
                    elif last_role == "object":
                        obj_near = obj_near or near
                    continue
            if target is None and source is None:  # not a role: part of the object's description
                obj_items += [*seg.prep, *seg.items]
        if target is None and place_pron is not None and (cls not in _PICKING and cls != TAKE
                                                          or place_pron == "inside"):
            target = "it-place"
        obj_items = _cut_subordinate(obj_items)
        obj: Ent | str | None = _head(obj_items, _is_pickupable)
        others = [x for x in obj_items if isinstance(x, Ent) and x is not obj]
        text = _text(obj_items)
        if isinstance(obj, Ent) and embed_object and _generic_head(obj_items):
            # what the speaker's clause in a description names is not what it describes ("the thing I scrub the
            # pans with"; "something to keep my keys together" is the key chain)
            speaker = next((k for k, x in enumerate(obj_items) if x in _SUBJECTS), None)
            named = {x.cat for x in obj_items[speaker:] if isinstance(x, Ent)} if speaker is not None else set()
            obj = self._embed(text, "object", exclude=named) or obj
        elif isinstance(obj, Ent):
            obj = self._refine_words(obj, obj_items)  # "my wrist clock", "the box with soft paper for the nose"
        if obj is None:
            obj = _pronoun(obj_items)
        if obj is None and embed_object:
            obj = self._embed(text, "object")
        for role, res in (("target", target), ("source", source)):
            if role in embedded and (obj is None or isinstance(obj, Ent) and isinstance(res, Ent)
                                     and not can_place(obj.cat, res.cat)):
                return None, embedded[role]
        if obj is None:
            return None, None
        return Reading("put", obj=obj, obj_text=text, target=target, source=source, obj_near=obj_near,
                       target_near=target_near, others=others), None

    def _refine(self, head: Ent, seg: _Seg, after: _Seg | None) -> Ent:
        """A receptacle named by a generic word ("table"), read with its modifiers and a landmark after it ("the
        little table by my bed" -> SideTable; ``lexicon.EmbeddingMatcher.refine``)."""
        words = [*seg.items, *((*after.prep, *after.items) if after is not None and after.kind == "near" else ())]
        return self._refine_words(head, words)

    def _refine_words(self, head: Ent, words: list) -> Ent:
        """``head`` read with the words of its phrase when it is a broad word (``lexicon.BROAD``)."""
        if not self.use_embeddings:
            return head
        return self.matcher.refine(head, _text(words))

    def _embed(self, text: str, slot: str, exclude=frozenset()) -> Ent | None:
        if not self.use_embeddings or not text.strip():
            return None
        ent, best, score = self.matcher.best(text, tuple(c for c in candidates(slot) if c not in exclude))
        trace = getattr(self._local, "unresolved", None)
        if ent is None and best is not None and trace is not None:
            trace.append({"phrase": text.strip(), "slot": slot, "best": best, "score": round(score, 3)})
        return ent

    # -- emission ----------------------------------------------------------------------------------------------

    def _emit(self, readings: list[Reading]) -> list[SubGoal]:
        mentions: list[str] = []
        sources: dict[str, str] = {}
        plan: list[SubGoal] = []
        state: dict[str, str | None] = {"hand": None, "topic": None}  # topic: the object of the clause before
        opened: set[str] = set()

        def last(ok, exclude=()) -> str | None:
            return next((m for m in reversed(mentions) if ok(m) and m not in exclude), None)

        def undone(obj: str) -> str | None:
            """A placement of ``obj`` taken back at once (only opening and closing between) said where it is:
            "there's a CD in the box; open the drawer and put it inside". Drops it; returns its receptacle."""
            k = len(plan) - 1
            while k >= 0 and plan[k].verb in ("Open", "Close"):
                k -= 1
            if k < 0 or plan[k].verb != "Put" or plan[k].obj != obj:
                return None
            rec = plan.pop(k).receptacle
            if k and plan[k - 1].verb == "Pick" and plan[k - 1].obj == obj:
                plan.pop(k - 1)
            return rec

        def pick(obj: str, source: str | None, near: str | None) -> None:
            if state["hand"] == obj:
                return
            was = undone(obj)
            if was:
                sources[obj] = source = was
            plan.append(SubGoal("Pick", obj, source=source or sources.get(obj), near=near))
            state["hand"] = obj

        for f in readings:
            if f.act == "mention":
                mentions.extend(e.cat for e in f.others)
                state["topic"] = next((e.cat for e in reversed(f.others) if _is_pickupable(e.cat)), state.get("topic"))
                continue
            if f.act == "locate":  # where the thing (the last one, for "it") is: the source of its Pick
                obj = f.obj.cat if isinstance(f.obj, Ent) else last(_is_pickupable)
                if obj is not None and obj != f.source.cat:
                    sources[obj] = f.source.cat
                    k = next((k for k in range(len(plan) - 1, -1, -1) if plan[k].obj == obj), None)
                    if k is not None and plan[k].verb == "Pick" and plan[k].source is None:
                        plan[k] = replace(plan[k], source=f.source.cat)
                    mentions.extend([f.source.cat, obj])
                    state["topic"] = obj
                continue
            if f.act in ("open", "close", "ensure_open"):
                # a pronoun or part ("close it", "shut the lid") is the last thing that opens, and so is a bare
                # "shut" ("lid open then shut again"); a bare "open" may name its thing later ("open, grab, close
                # the drawer"), and the checker opens what the plan closes
                bare = f.act == "close" and not f.obj_text
                cat = f.obj.cat if isinstance(f.obj, Ent) else last(_is_openable) if f.obj or bare else None
                if cat is None:
                    continue
                mentions.append(cat)
                if f.act == "close":
                    plan.append(SubGoal("Close", cat))
                    opened.discard(cat)
                elif cat not in opened:
                    plan.append(SubGoal("Open", cat))
                    opened.add(cat)
                continue
            into = last(_holds) if f.act == "put" and f.target == "it-place" and not isinstance(f.obj, Ent) else None
            # "hide it in there": "it" is not the container it goes into
            if f.obj == _PREV and state.get("topic"):
                obj = state["topic"]
            else:
                obj = f.obj.cat if isinstance(f.obj, Ent) else last(_is_pickupable, exclude={into})
            said = content_words(f.obj.text) if isinstance(f.obj, Ent) and f.obj.how.startswith("embedding") else []
            if len(said) == 1:
                # "the bottle" after the pump soap is that soap bottle: a definite noun that names a word of
                # something just mentioned refers to it
                obj = last(lambda m, w=said[0]: _is_pickupable(m) and w in words_of(CATEGORIES[m].text)) or obj
            if obj is None:
                continue
            src = f.source.cat if isinstance(f.source, Ent) else None
            if src:
                sources[obj] = src
            # the clause's object is its last mention: "take the apple from the bowl and put it on the table" puts
            # the apple, not the bowl it came from (nor a landmark named beside it)
            mentions.extend([*(e.cat for e in f.others), *([src] if src else []), obj])
            state["topic"] = obj
            pick(obj, src, f.obj_near.cat if f.obj_near else None)
            if f.act == "pick":
                continue
            if isinstance(f.target, Ent):
                rec = f.target.cat
            elif f.target == "it-place":  # "put the cup from the counter in there": not where it comes from
                rec = last(_holds, exclude={obj, sources.get(obj)})
            else:
                rec = None
            if rec is None:
                continue
            # the receptacle after its landmark: "in the cabinet next to the fridge and close it" closes the cabinet
            mentions.extend([*([f.target_near.cat] if f.target_near else []), rec])
            plan.append(SubGoal("Put", obj, rec, near=f.target_near.cat if f.target_near else None))
            state["hand"] = None
        return plan

    @staticmethod
    def _describe(f: Reading) -> str:
        if f.act == "mention":
            return "mention " + ", ".join(e.cat for e in f.others)
        def show(x):
            return x.cat if isinstance(x, Ent) else (x or "")

        parts = [f.act, show(f.obj)]
        if f.target is not None:
            parts.append("-> " + show(f.target))
        if f.source is not None:
            parts.append("from " + show(f.source))
        return " ".join(p for p in parts if p)


def unresolved_reason(ex: dict) -> str:
    """Why an explained instruction (``RulePlanner.explain``) gave no sub-goal, in one line: the phrases the
    embedding turned down (with their best candidate), else the clauses read as nothing or as mentions only."""
    if ex["unresolved"]:
        return "; ".join(f"could not resolve '{u['phrase']}' as {u['slot']} (best {u['best']} {u['score']:.2f})"
                         for u in ex["unresolved"])
    idle = [c["text"] for c in ex["clauses"] if not c["read"] or c["read"].startswith("mention")]
    if idle:
        return "no action asked in " + "; ".join(f"'{t}'" for t in idle)
    return "nothing to do"
