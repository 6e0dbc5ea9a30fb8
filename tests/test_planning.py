"""Planning: the rule parser on every task instruction, the plan checker, the oracle, the LLM planner against a
local fake endpoint, the CLI helpers, and the no-simulator import boundary."""

from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

from hitmem_cli.bench.spec import load_task_file, task_files
from hitmem_cli.errors import HitmemError
from hitmem_cli.perception.embeddings import get_encoder
from hitmem_cli.planning import (
    PLANNERS,
    Plan,
    PlannerError,
    SubGoal,
    accuracy,
    check_plan,
    lcs_length,
    make_planner,
    parser_accuracy,
    plan_instruction,
)
from hitmem_cli.planning.llm import FEW_SHOT, LLMPlanner, build_messages, parse_reply
from hitmem_cli.planning.oracle import OraclePlanner
from hitmem_cli.planning.rule import RulePlanner

PLANNING = Path(__file__).resolve().parent.parent / "hitmem_cli" / "planning"
LEVELS = ("clear", "medium", "vague")

# Measured with the rule planner after repair (exact, subgoal_acc) on all 302 task files (dyna v1 60, dyna v2 72,
# smoke 4, houses-v1 6, generalization 40, the house set v4 60 and v5 60): clear 1.000 / 1.000, medium 1.000 /
# 1.000, vague 0.980 / 0.987 (dyna v1 alone: vague 1.000 / 1.000; dyna v2 alone: 0.972 / 0.979, its vague wordings
# from the drafter's phrase lists). Before the cue words: 0.967 / 0.983; before the dev half's bare-place,
# small-slot and anaphora rules: vague 0.940 / 0.975 (dyna v2 0.917 / 0.961). On the 242 files before v5, with the
# grammar before the held-out dev half's statement, pronoun and undone-placement rules: medium 0.996 / 0.998,
# vague 0.909 / 0.958 (dyna v2 0.861 / 0.936).
VAGUE_EXACT, VAGUE_SUBGOAL, MARGIN = 0.980, 0.987, 0.04


# ---- fixtures --------------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def encoder():
    enc = get_encoder()
    enc.encode(["a photo of a candle"])  # load once for the module (a few seconds)
    return enc


@pytest.fixture(scope="module")
def rule(encoder):
    return RulePlanner(encoder)


@pytest.fixture(scope="module")
def tasks():
    return [load_task_file(p) for p in task_files().values()]


@pytest.fixture(scope="module")
def scores(tasks, rule):
    return parser_accuracy(tasks, rule)


def _plan(rule, text):
    return [sg.gold() for sg in plan_instruction(rule, text).subgoals]


# ---- the rule parser on the task files -------------------------------------------------------------------------

def test_every_task_file_is_scored(tasks, scores):
    assert len(tasks) == 302  # dyna v1 60, dyna v2 72, smoke 4, houses-v1 6, generalization 40, house sets 60 + 60
    for level in LEVELS:
        assert scores[level]["n"] == len(tasks)
    print("\nrule planner, all task files:",
          {lv: (round(s["exact"], 3), round(s["subgoal_acc"], 3)) for lv, s in scores.items()})


def test_clear_instructions_parse_exactly_for_every_task(scores):
    assert scores["clear"]["misses"] == [], scores["clear"]["misses"]
    assert scores["clear"]["exact"] == 1.0 and scores["clear"]["errors"] == []


def test_medium_instructions(scores):
    assert scores["medium"]["exact"] >= 0.9, scores["medium"]["misses"]
    assert scores["medium"]["subgoal_acc"] >= 0.95


def test_vague_instructions_at_the_measured_level(scores):
    s = scores["vague"]
    print(f"\nvague: exact {s['exact']:.3f}, subgoal_acc {s['subgoal_acc']:.3f}; misses:")
    for m in s["misses"]:
        print("  ", m)
    assert s["exact"] >= VAGUE_EXACT - MARGIN
    assert s["subgoal_acc"] >= VAGUE_SUBGOAL - MARGIN


def test_dyna_figures(tasks, rule):
    dyna = [t for t in tasks if t.benchmark_version == 1 and not t.id.startswith(("smoke_", "house_", "gen_"))]
    got = parser_accuracy(dyna, rule, levels=("vague",))
    assert got["vague"]["n"] == 60 and got["vague"]["exact"] >= 0.9


# Phrasings written for this test (not from the task files): how the grammar does on wording it was not built on.
HELD_OUT = [
    ("Grab the apple from the counter and drop it in the bowl.", [["Pick", "Apple"], ["Put", "Apple", "Bowl"]]),
    ("Put the book back on the shelf.", [["Pick", "Book"], ["Put", "Book", "Shelf"]]),
    ("Could you bring me the remote?", [["Pick", "RemoteControl"]]),
    ("Take the mug out of the microwave and put it in the sink.", [["Pick", "Mug"], ["Put", "Mug", "Sink"]]),
    ("Please throw the newspaper on the couch.", [["Pick", "Newspaper"], ["Put", "Newspaper", "Sofa"]]),
    ("Move the laptop from the bed to the desk.", [["Pick", "Laptop"], ["Put", "Laptop", "Desk"]]),
    ("Open the fridge and put the lettuce inside, then close it.",
     [["Open", "Fridge"], ["Pick", "Lettuce"], ["Put", "Lettuce", "Fridge"], ["Close", "Fridge"]]),
    ("Shut the microwave.", [["Close", "Microwave"]]),
    ("I want my alarm clock on the nightstand.", [["Pick", "AlarmClock"], ["Put", "AlarmClock", "SideTable"]]),
    ("The potato goes in the pot.", [["Pick", "Potato"], ["Put", "Potato", "Pot"]]),
    ("Hang the towel on the towel rack.", [["Pick", "Towel"], ["Put", "Towel", "TowelHolder"]]),
    ("Could you set the vase on the coffee table and the candle on the side table?",
     [["Pick", "Vase"], ["Put", "Vase", "CoffeeTable"], ["Pick", "Candle"], ["Put", "Candle", "SideTable"]]),
    ("Put the plate in the cupboard and close the cupboard.",
     [["Open", "Cabinet"], ["Pick", "Plate"], ["Put", "Plate", "Cabinet"], ["Close", "Cabinet"]]),
    ("Pick up the teddy bear, then put it on the armchair.", [["Pick", "TeddyBear"], ["Put", "TeddyBear", "ArmChair"]]),
    ("My pillow should be on the bed.", [["Pick", "Pillow"], ["Put", "Pillow", "Bed"]]),
    ("Please get the pepper shaker and keep it in your hand.", [["Pick", "PepperShaker"]]),
    ("Store the frying pan in the cabinet.", [["Pick", "Pan"], ["Put", "Pan", "Cabinet"]]),
    ("Can you take the egg out of the fridge and put it on the plate? Don't leave the fridge open.",
     [["Open", "Fridge"], ["Pick", "Egg"], ["Put", "Egg", "Plate"], ["Close", "Fridge"]]),
    ("Leave the phone on the ottoman.", [["Pick", "CellPhone"], ["Put", "CellPhone", "Ottoman"]]),
    ("Place the basketball on the chair, then hold the baseball bat.",
     [["Pick", "BasketBall"], ["Put", "BasketBall", "Chair"], ["Pick", "BaseballBat"]]),
    ("Put the cd into the box and put the box on the tv stand.",
     [["Pick", "CD"], ["Put", "CD", "Box"], ["Pick", "Box"], ["Put", "Box", "TVStand"]]),
    ("Could you move the soap to the bathtub?", [["Pick", "SoapBar"], ["Put", "SoapBar", "Bathtub"]]),
    ("The rag belongs in the laundry hamper.", [["Pick", "Cloth"], ["Put", "Cloth", "LaundryHamper"]]),
    ("Put the watch in the drawer and leave the drawer open.",
     [["Open", "Drawer"], ["Pick", "Watch"], ["Put", "Watch", "Drawer"]]),
    ("I left my glasses case somewhere; put my keys on the dresser.",
     [["Pick", "KeyChain"], ["Put", "KeyChain", "Dresser"]]),
    ("Put the knife in the sink, please, and then put the fork in the sink too.",
     [["Pick", "Knife"], ["Put", "Knife", "Sink"], ["Pick", "Fork"], ["Put", "Fork", "Sink"]]),
    ("Carry the kettle to the stove.", [["Pick", "Kettle"], ["Put", "Kettle", "StoveBurner"]]),
    ("Take the salt from the shelf to the counter, and after that bring the pepper to the counter too.",
     [["Pick", "SaltShaker"], ["Put", "SaltShaker", "CounterTop"], ["Pick", "PepperShaker"],
      ["Put", "PepperShaker", "CounterTop"]]),
    ("Get the tomato out of the fridge and close the fridge door.",
     [["Open", "Fridge"], ["Pick", "Tomato"], ["Close", "Fridge"]]),
    ("Could you grab my mobile and put it on the desk?", [["Pick", "CellPhone"], ["Put", "CellPhone", "Desk"]]),
    ("Something to read should be on the coffee table.", [["Pick", "Book"], ["Put", "Book", "CoffeeTable"]]),
]


def test_held_out_phrasings(rule):
    misses = [(text, _plan(rule, text), gold) for text, gold in HELD_OUT if _plan(rule, text) != gold]
    assert len(misses) <= 1, misses


def test_hints_pronouns_and_state_words(rule):
    p = plan_instruction(rule, "Pick up the toilet paper from the shelf and put it on the side table next to the bed.")
    assert p.subgoals == [SubGoal("Pick", "ToiletPaper", source="Shelf"),
                          SubGoal("Put", "ToiletPaper", "SideTable", near="Bed")]
    p = plan_instruction(rule, "Could you open the drawer and put my pen inside? You can leave it open.")
    assert p.gold() == [["Open", "Drawer"], ["Pick", "Pen"], ["Put", "Pen", "Drawer"]]
    p = plan_instruction(rule, "Please take my credit card from the drawer to the shelf, and shut the drawer.")
    assert p.gold() == [["Open", "Drawer"], ["Pick", "CreditCard"], ["Put", "CreditCard", "Shelf"],
                        ["Close", "Drawer"]]
    assert p.subgoals[1].source == "Drawer" and any("inserted <Open, Drawer>" in r for r in p.repairs)
    # "the box itself", "it" after a remark, compounds ("towel for my hands"), rooms are not receptacles
    assert _plan(rule, "My phone should be kept in the box, and the box itself belongs on the dresser.") == [
        ["Pick", "CellPhone"], ["Put", "CellPhone", "Box"], ["Pick", "Box"], ["Put", "Box", "Dresser"]]
    assert _plan(rule, "I'm done with my watch. Keep it in the box.") == [["Pick", "Watch"], ["Put", "Watch", "Box"]]
    assert _plan(rule, "The towel for my hands goes on the towel rack.") == [
        ["Pick", "HandTowel"], ["Put", "HandTowel", "TowelHolder"]]
    assert _plan(rule, "Put the sponge on the counter in the kitchen.") == [
        ["Pick", "DishSponge"], ["Put", "DishSponge", "CounterTop"]]
    # "it" after a source that could itself be picked up is the object, not the bowl or cup it came from
    assert _plan(rule, "Take the apple from the bowl and put it on the table.") == [
        ["Pick", "Apple"], ["Put", "Apple", "DiningTable"]]
    assert _plan(rule, "Grab the spoon out of the cup in the kitchen and hold on to it.") == [["Pick", "Spoon"]]
    assert _plan(rule, "Get the pen from the box next to the lamp, then drop it on the bed.") == [
        ["Pick", "Pen"], ["Put", "Pen", "Bed"]]


def test_lexicon_only_mode_still_reads_every_clear_instruction(tasks):
    lex = RulePlanner(use_embeddings=False)
    got = parser_accuracy(tasks, lex, levels=("clear",))
    assert got["clear"]["exact"] == 1.0, got["clear"]["misses"]
    assert not lex.matcher._tables  # the encoder was never asked


def test_embedding_fallback_resolves_descriptions_and_rejects_filler(rule):
    assert _plan(rule, "Hold on to the thing I wear on my wrist.") == [["Pick", "Watch"]]
    assert _plan(rule, "Things are all over the place.") == []
    assert _plan(rule, "Put stuff on the shelf.") == []


def test_rule_planner_rejects_an_empty_instruction(rule):
    with pytest.raises(PlannerError):
        rule.plan("   ")


def test_a_plan_the_rule_planner_cannot_make_says_which_phrase_failed(rule):
    """No sub-goal is never a silent empty plan: the error names the phrase the embedding turned down, with its
    best candidate, or the clauses that ask for nothing."""
    plan = rule.plan("Fetch me the flurbish.")
    assert plan.subgoals == [] and plan.error.startswith("rule planner: no sub-goal: could not resolve ")
    assert "'the flurbish' as object (best " in plan.error  # "fetch me X": the thing is X
    plan = rule.plan("The mug is pretty.")
    assert plan.subgoals == [] and plan.error == "rule planner: no sub-goal: no action asked in 'the mug is pretty'"
    assert rule.plan("Put the mug in the sink.").error == ""


def test_rule_planner_explains_each_phrase_with_its_score(rule):
    ex = rule.explain("Grab something to spread butter with and leave it where I wash my hands.")
    got = {e.text: (e.cat, e.how) for e in ex["phrases"]}
    # cue words, 0.1 each: "spread" and "butter" are the butter knife's alone, "hands" the sink's among receptacles
    assert got == {"something to spread butter with": ("ButterKnife", "embedding + cue"),
                   "where i wash my hands": ("Sink", "embedding + cue")}
    assert all(0.5 < e.score < 1.0 for e in ex["phrases"])
    assert [c["read"] for c in ex["clauses"]] == ["pick ButterKnife", "put it -> Sink"]


def test_plan_explain_on_the_cli(capsys):
    from hitmem_cli.cli import main

    with pytest.raises(SystemExit) as e:
        main(["plan", "--explain", "Put something to spread butter with on the plate."])
    assert e.value.code == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "clause 'put something to spread butter with on the plate': put ButterKnife -> Plate"
    assert any(line.startswith('  "something to spread butter with" -> ButterKnife (embedding + cue 0.')
               for line in out)
    assert '  "plate" -> Plate (lexicon 1.00)' in out and out[-1] == "<Put, ButterKnife, Plate>"
    for argv in (["plan", "--explain", "--planner", "oracle", "--task", "smoke_kitchen", "x"],
                 ["plan", "--explain", "Fetch me the flurbish."]):
        with pytest.raises(SystemExit) as e:
            main(argv)
        assert e.value.code == 2
    err = capsys.readouterr().err
    assert "--explain: the oracle planner does not explain" in err and "could not resolve 'the flurbish'" in err


# ---- the checker -----------------------------------------------------------------------------------------------

def test_every_gold_plan_passes_the_checker_unchanged(tasks):
    for t in tasks:
        out, repairs = check_plan(t.subgoals)
        assert [sg.gold() for sg in out] == t.subgoals and repairs == [], (t.id, repairs)


def test_checker_inserts_a_missing_pick_and_a_missing_open():
    out, repairs = check_plan([["Put", "Tomato", "Fridge"], ["Close", "Fridge"]])
    assert [s.gold() for s in out] == [["Open", "Fridge"], ["Pick", "Tomato"], ["Put", "Tomato", "Fridge"],
                                       ["Close", "Fridge"]]
    assert len(repairs) == 2 and any("Pick" in r for r in repairs) and any("Open" in r for r in repairs)
    # the Put's source hint goes to the inserted Pick
    out, _ = check_plan([SubGoal("Put", "Book", "Shelf", source="Desk")])
    assert out[0] == SubGoal("Pick", "Book", source="Desk")


def test_checker_open_state_rules():
    # an Open said late moves up in front of the Pick of the object that goes in
    out, repairs = check_plan([["Pick", "KeyChain"], ["Put", "KeyChain", "Box"], ["Open", "Box"]])
    assert [s.gold() for s in out] == [["Open", "Box"], ["Pick", "KeyChain"], ["Put", "KeyChain", "Box"]]
    assert repairs and repairs[0].startswith("moved <Open, Box>")
    # a Pick from a source the plan closes later
    out, _ = check_plan([SubGoal("Pick", "Egg", source="Fridge"), SubGoal("Put", "Egg", "Sink"),
                         SubGoal("Close", "Fridge")])
    assert [s.gold() for s in out] == [["Open", "Fridge"], ["Pick", "Egg"], ["Put", "Egg", "Sink"],
                                       ["Close", "Fridge"]]
    # implicit open (the gold convention) vs explicit opens of carriers
    plan = [["Pick", "Kettle"], ["Put", "Kettle", "Cabinet"], ["Pick", "Pen"], ["Put", "Pen", "Box"]]
    assert check_plan(plan)[1] == []
    out, repairs = check_plan(plan, implicit_open=False)
    assert [s.gold() for s in out] == [["Open", "Cabinet"], *plan]  # Box, a carried container, is not forced open
    # an Open right after a Pick goes in front of it (what is picked goes in, or came out)
    out, repairs = check_plan([["Pick", "SoapBottle"], ["Open", "Drawer"], ["Put", "SoapBottle", "Toilet"],
                               ["Close", "Drawer"]])
    assert [s.gold() for s in out] == [["Open", "Drawer"], ["Pick", "SoapBottle"], ["Put", "SoapBottle", "Toilet"],
                                       ["Close", "Drawer"]]
    assert repairs == ["moved <Open, Drawer> before <Pick, SoapBottle>: a plan opens a container before it picks "
                       "what goes in or comes out"]
    # a Close of what the plan never opened: what it took came out of it (the Pick from it, else the last one)
    out, repairs = check_plan([["Pick", "Pen"], ["Put", "Pen", "Desk"], ["Close", "Drawer"]])
    assert [s.gold() for s in out] == [["Open", "Drawer"], ["Pick", "Pen"], ["Put", "Pen", "Desk"],
                                       ["Close", "Drawer"]]
    assert out[1].source == "Drawer" and repairs[0].startswith("inserted <Open, Drawer> before <Pick, Pen>")
    out, _ = check_plan([SubGoal("Pick", "Egg", source="Fridge"), SubGoal("Put", "Egg", "Sink"),
                         SubGoal("Pick", "Pen"), SubGoal("Put", "Pen", "Desk"), SubGoal("Close", "Fridge")])
    assert [s.gold() for s in out][:2] == [["Open", "Fridge"], ["Pick", "Egg"]]
    assert check_plan([["Close", "Fridge"]]) == ([SubGoal("Close", "Fridge")], [])  # nothing taken: as it is
    # duplicates are dropped
    out, repairs = check_plan([["Open", "Drawer"], ["Open", "Drawer"], ["Pick", "Pen"], ["Pick", "Pen"]])
    assert [s.gold() for s in out] == [["Open", "Drawer"], ["Pick", "Pen"]] and len(repairs) == 2


@pytest.mark.parametrize("plan, words", [
    ([["Grab", "Book"]], ["unknown verb 'Grab'", "Pick"]),
    ([["Pick", "Boook"]], ["unknown object category 'Boook'", "Did you mean: Book?"]),
    ([["Pick", "Book"], ["Put", "Book", "Sink"]], ["Book", "Sink", "cannot be placed"]),
    ([["Pick", "Book"], ["Pick", "Pen"]], ["while holding Book"]),
    ([["Pick", "Book"], ["Put", "Pen", "Shelf"]], ["while holding Book"]),
    ([["Pick", "Fridge"]], ["cannot be picked up"]),
    ([["Open", "Book"]], ["cannot be opened"]),
    ([["Put", "Book"]], ["Put takes 2 arguments"]),
    ([["Pick", "Book", "Shelf"]], ["Pick takes 1 argument"]),
    ([SubGoal("Pick", "Book", source="Pen")], ["source Pen holds nothing"]),
])
def test_checker_errors_are_one_line(plan, words):
    with pytest.raises(PlannerError) as e:
        check_plan(plan)
    msg = str(e.value)
    assert "\n" not in msg and isinstance(e.value, HitmemError)
    for w in words:
        assert w in msg, msg


def test_subgoal_and_plan_formats():
    sg = SubGoal("Put", "Book", "Sofa", source="Desk", near="Television")
    assert sg.gold() == ["Put", "Book", "Sofa"] and sg.describe() == "<Put, Book, Sofa>"
    assert SubGoal.from_gold(["Pick", "Book"]) == SubGoal("Pick", "Book")
    p = Plan([SubGoal("Pick", "Book"), sg], planner="x")
    assert p.gold() == [["Pick", "Book"], ["Put", "Book", "Sofa"]] and p.repairs == [] and p.error == ""
    assert p.describe() == "<Pick, Book> <Put, Book, Sofa>"


def test_accuracy_figures():
    gold = [["Pick", "Book"], ["Put", "Book", "Sofa"]]
    assert accuracy([SubGoal("Pick", "Book"), SubGoal("Put", "Book", "Sofa")], gold) == {"exact": True,
                                                                                       "subgoal_acc": 1.0}
    got = accuracy([SubGoal("Pick", "Book"), SubGoal("Put", "Book", "Bed"), SubGoal("Pick", "Pen")], gold)
    assert got == {"exact": False, "subgoal_acc": pytest.approx(1 / 3)}
    assert accuracy([], gold)["subgoal_acc"] == 0.0
    assert lcs_length("abcde", "ace") == 3 and lcs_length([], [1]) == 0


# ---- oracle and registry ---------------------------------------------------------------------------------------

def test_oracle_returns_the_gold_plan(tasks):
    oracle = make_planner("oracle")
    assert isinstance(oracle, OraclePlanner)
    for t in tasks[:5]:
        assert oracle.plan("whatever", task=t).gold() == t.subgoals
    assert parser_accuracy(tasks, oracle)["vague"]["exact"] == 1.0
    with pytest.raises(PlannerError, match="needs the task"):
        oracle.plan("put the book on the sofa")


def test_planner_registry():
    assert PLANNERS.names() == ["llm", "oracle", "rule"]
    with pytest.raises(HitmemError, match="Did you mean: rule"):
        make_planner("rul")
    with pytest.raises(PlannerError, match="planner 'oracle'"):
        make_planner("oracle", bogus=1)


# ---- the LLM planner -------------------------------------------------------------------------------------------

def _completion(content: str) -> bytes:
    return json.dumps({"choices": [{"index": 0, "message": {"role": "assistant", "content": content}}]}).encode()


class _FakeLLM:
    """A local OpenAI-compatible endpoint: each request takes the next step of ``script`` (the last repeats).

    Steps: ("reply", text) -> 200 with a chat completion; ("status", code) -> that HTTP error; ("sleep", s, text)
    -> answer after s seconds; ("raw", bytes) -> 200 with that body.
    """

    def __init__(self):
        self.script: list[tuple] = [("reply", "{}")]
        self.requests: list[tuple[str, dict, dict]] = []
        fake = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args):  # quiet
                pass

            def do_POST(self):
                n = int(self.headers.get("Content-Length", 0))
                body = json.loads(self.rfile.read(n) or b"{}")
                fake.requests.append((self.path, dict(self.headers), body))
                step = fake.script[min(len(fake.requests), len(fake.script)) - 1]
                try:
                    if step[0] == "sleep":
                        time.sleep(step[1])
                        step = ("reply", step[2])
                    if step[0] == "status":
                        payload, code = b'{"error": {"message": "boom"}}', step[1]
                    else:
                        payload, code = (_completion(step[1]) if step[0] == "reply" else step[1]), 200
                    self.send_response(code)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(payload)))
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):  # the client gave up (timeout test)
                    pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.server.server_address[1]}/v1"
        self.thread = threading.Thread(target=self.server.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)
        self.thread.start()

    def close(self):
        self.server.shutdown()
        self.server.server_close()


@pytest.fixture()
def fake_llm():
    srv = _FakeLLM()
    yield srv
    srv.close()


GOOD = json.dumps({"subgoals": [["Pick", "Book"], ["Put", "Book", "Sofa"]]})


def _llm(srv, **kw):
    kw.setdefault("retries", 2)
    return LLMPlanner(srv.url, "test-model", "sk-test", timeout_s=kw.pop("timeout_s", 5.0), retry_delay_s=0, **kw)


def test_llm_good_reply_and_request(fake_llm):
    fake_llm.script = [("reply", GOOD)]
    plan = _llm(fake_llm).plan("Put the book on the couch.")
    assert plan.gold() == [["Pick", "Book"], ["Put", "Book", "Sofa"]] and plan.planner == "llm"
    assert plan.error == "" and plan.raw == GOOD
    path, headers, body = fake_llm.requests[0]
    assert path == "/v1/chat/completions"
    assert headers.get("Authorization") == "Bearer sk-test"
    assert body["model"] == "test-model" and body["temperature"] == 0
    assert body["messages"][0]["role"] == "system" and "Pick" in body["messages"][0]["content"]
    assert body["messages"][-1] == {"role": "user", "content": "Put the book on the couch."}


def test_llm_reply_in_code_fences_with_text_around(fake_llm):
    fake_llm.script = [("reply", "Sure! Here is the plan:\n```json\n" + GOOD + "\n```\nLet me know.")]
    assert _llm(fake_llm).plan("x").gold() == [["Pick", "Book"], ["Put", "Book", "Sofa"]]


def test_llm_malformed_then_good_is_retried_with_feedback(fake_llm):
    fake_llm.script = [("reply", '{"subgoals": [["Pick", "Book"'), ("reply", GOOD)]
    plan = _llm(fake_llm).plan("x")
    assert plan.gold() == [["Pick", "Book"], ["Put", "Book", "Sofa"]] and len(fake_llm.requests) == 2
    retry_msgs = fake_llm.requests[1][2]["messages"]
    assert retry_msgs[-1]["role"] == "user" and "not valid" in retry_msgs[-1]["content"]


def test_llm_always_malformed_uses_the_fallback_or_raises(fake_llm, rule):
    fake_llm.script = [("reply", "I cannot help with that.")]
    plan = _llm(fake_llm, fallback=rule).plan("Put the book on the couch.")
    assert plan.planner == "rule" and plan.gold() == [["Pick", "Book"], ["Put", "Book", "Sofa"]]
    assert "no JSON plan" in plan.error and "after 3 attempts" in plan.error and len(fake_llm.requests) == 3
    with pytest.raises(PlannerError) as e:
        _llm(fake_llm, retries=0).plan("x")
    assert "\n" not in str(e.value) and "after 1 attempt" in str(e.value)


def test_llm_unknown_category_gets_a_did_you_mean(fake_llm):
    fake_llm.script = [("reply", '{"subgoals": [["Pick", "Bok"]]}')]
    with pytest.raises(PlannerError, match="unknown category 'Bok'. Did you mean: Book?"):
        _llm(fake_llm, retries=0).plan("x")
    # names are matched loosely, and the paper's <Pick, X, Where> keeps the place as the source hint
    fake_llm.script = [("reply", '[["pick", "apple", "dining table"], ["Put", "Apple", "refrigerator"]]')]
    plan = _llm(fake_llm).plan("x")
    assert plan.subgoals == [SubGoal("Pick", "Apple", source="DiningTable"), SubGoal("Put", "Apple", "Fridge")]


def test_llm_timeout_is_handled(fake_llm, rule):
    fake_llm.script = [("sleep", 1.0, GOOD)]
    t0 = time.monotonic()
    plan = _llm(fake_llm, timeout_s=0.2, retries=1, fallback=rule).plan("Take the book.")
    assert time.monotonic() - t0 < 1.5
    assert "no answer within 0.2 s" in plan.error and plan.gold() == [["Pick", "Book"]]


def test_llm_http_500_is_retried_then_reported(fake_llm):
    fake_llm.script = [("status", 500)]
    with pytest.raises(PlannerError, match="HTTP 500") as e:
        _llm(fake_llm, retries=1).plan("x")
    assert "\n" not in str(e.value) and len(fake_llm.requests) == 2
    fake_llm.script = [("status", 500), ("reply", GOOD)]
    fake_llm.requests.clear()
    assert _llm(fake_llm).plan("x").gold()[0] == ["Pick", "Book"]


def test_llm_client_errors_are_not_retried(fake_llm):
    fake_llm.script = [("status", 401)]
    with pytest.raises(PlannerError, match="HTTP 401"):
        _llm(fake_llm).plan("x")
    assert len(fake_llm.requests) == 1


def test_llm_connection_refused(rule):
    srv = _FakeLLM()
    url = srv.url
    srv.close()  # nothing listens there any more
    planner = LLMPlanner(url, "m", timeout_s=1.0, retries=1, retry_delay_s=0, fallback=rule)
    plan = planner.plan("Take the book.")
    assert "cannot connect" in plan.error and plan.gold() == [["Pick", "Book"]]


def test_llm_configuration(monkeypatch):
    for var in ("HITMEM_LLM_BASE_URL", "OPENAI_BASE_URL", "HITMEM_LLM_MODEL", "HITMEM_LLM_API_KEY", "OPENAI_API_KEY"):
        monkeypatch.delenv(var, raising=False)
    with pytest.raises(PlannerError, match="HITMEM_LLM_BASE_URL"):
        LLMPlanner()
    with pytest.raises(PlannerError, match="HITMEM_LLM_MODEL"):
        LLMPlanner("http://localhost:1/v1")
    with pytest.raises(PlannerError, match="not an http"):
        LLMPlanner("localhost:1", "m")
    monkeypatch.setenv("OPENAI_BASE_URL", "http://example.invalid/v1/")
    monkeypatch.setenv("HITMEM_LLM_MODEL", "m1")
    monkeypatch.setenv("OPENAI_API_KEY", "k1")
    p = make_planner("llm", fallback="rule")
    assert (p.url, p.model, p.api_key) == ("http://example.invalid/v1/chat/completions", "m1", "k1")
    assert isinstance(p.fallback, RulePlanner)
    monkeypatch.setenv("HITMEM_LLM_BASE_URL", "http://other.invalid/v1")
    assert LLMPlanner().base_url == "http://other.invalid/v1"


@pytest.fixture()
def no_llm_env(monkeypatch):
    for var in ("HITMEM_LLM_BASE_URL", "OPENAI_BASE_URL", "HITMEM_LLM_MODEL", "HITMEM_LLM_API_KEY", "OPENAI_API_KEY",
                "HITMEM_LLM_CACHE"):
        monkeypatch.setenv(var, "")  # so that teardown restores what was there (or nothing), whatever a test sets
        monkeypatch.delenv(var)


def test_llm_recording_replays_offline_turn_for_turn(fake_llm, tmp_path, no_llm_env):
    """Recorded once against the endpoint (a malformed answer and its retry included), the plan comes back from
    the file with the endpoint gone and no model named; a request not recorded is an error naming the file."""
    rec = tmp_path / "llm.jsonl"
    fake_llm.script = [("reply", '{"subgoals": [["Pick", "Book"'), ("reply", GOOD)]
    first = _llm(fake_llm, cache=rec).plan("Put the book on the couch.")
    assert len(fake_llm.requests) == 2 and len(rec.read_text().splitlines()) == 2
    again = _llm(fake_llm, cache=rec).plan("Put the book on the couch.")  # with the endpoint: from the file
    assert len(fake_llm.requests) == 2 and again.gold() == first.gold()
    fake_llm.close()
    replay = LLMPlanner(cache=rec, retry_delay_s=0)
    assert replay.model == "test-model" and "recording" in replay.url
    plan = replay.plan("Put the book on the couch.")
    assert plan.gold() == first.gold() == [["Pick", "Book"], ["Put", "Book", "Sofa"]] and plan.raw == GOOD
    with pytest.raises(PlannerError, match="not in the recording .*llm.jsonl") as e:
        replay.plan("Take the apple.")
    assert "after 1 attempt" in str(e.value)  # not retried: the file will not change its mind
    rule_plan = LLMPlanner(cache=rec, fallback="rule").plan("Take the apple.")
    assert rule_plan.gold() == [["Pick", "Apple"]] and "not in the recording" in rule_plan.error


def test_llm_recording_bad_files(tmp_path, no_llm_env):
    with pytest.raises(PlannerError, match="no such folder"):
        LLMPlanner(cache=tmp_path / "missing" / "llm.jsonl")
    with pytest.raises(PlannerError, match="is a folder"):
        LLMPlanner(cache=tmp_path)
    with pytest.raises(PlannerError, match="HITMEM_LLM_BASE_URL.*--llm-cache"):
        LLMPlanner()
    rec = tmp_path / "llm.jsonl"
    line = {"key": "k1", "model": "m1", "request": {}, "content": GOOD}
    rec.write_text("not json\n" + json.dumps(line) + "\n")
    with pytest.raises(PlannerError, match="line 1 is not a recorded answer"):
        LLMPlanner(cache=rec)
    rec.write_text(json.dumps(line) + "\n" + json.dumps(line | {"key": "k2", "model": "m2"}) + "\n" + '{"key": "k')
    with pytest.raises(PlannerError, match=r"no model.*\(the recording has m1, m2\)"):
        LLMPlanner(cache=rec)  # a torn last line is skipped, two models leave the choice to the user
    assert LLMPlanner(cache=rec, model="m2").model == "m2"


def test_llm_cache_option_on_the_cli(fake_llm, tmp_path, no_llm_env, monkeypatch, capsys):
    from hitmem_cli.bench.suites import Variant, _available
    from hitmem_cli.cli import main

    rec = tmp_path / "llm.jsonl"
    fake_llm.script = [("reply", GOOD)]
    _llm(fake_llm, cache=rec).plan("Put the book on the couch.")
    fake_llm.close()
    assert not _available(Variant(name="llm", planner="llm", needs="llm"))
    with pytest.raises(SystemExit) as e:
        main(["plan", "Put the book on the couch.", "--planner", "llm", "--llm-cache", str(rec)])
    assert e.value.code == 0 and "Sofa" in capsys.readouterr().out
    assert os.environ["HITMEM_LLM_CACHE"] == str(rec.resolve())
    assert _available(Variant(name="llm", planner="llm", needs="llm"))  # the suite's LLM rows run from the file
    with pytest.raises(SystemExit) as e:
        main(["plan", "x", "--planner", "llm", "--llm-cache", str(tmp_path / "nope" / "llm.jsonl")])
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and "nope" in err and "no such folder" in err


# The rule planner on the held-out wordings (wordings/heldout/, written without the planner in view; README,
# "Planning"): exact plans on the test half. A change of the planner that moves them updates README's figures too.
HELDOUT_TEST_EXACT = {"clear": 1.0, "medium": 0.983, "vague": 0.694}
AUTHORS = ("author_a", "author_b", "author_c", "author_d", "author_e")


def test_every_category_a_plan_can_name_says_what_it_is_for():
    from hitmem_cli.planning.lexicon import BROAD, USES
    from hitmem_cli.vocabulary import CATEGORIES

    named = {c for c, i in CATEGORIES.items() if i.pickupable or i.receptacle}
    assert set(USES) == named and all(USES[c] and all(u.strip() for u in USES[c]) for c in USES)
    assert all(set(kinds) <= named for kinds in BROAD.values())


def test_usage_bank_describes_every_category_a_plan_can_name_without_repeats():
    from hitmem_cli.planning.lexicon import USES
    from hitmem_cli.planning.usage_bank import BANK

    assert set(USES) <= set(BANK)
    for cat, descs in BANK.items():
        assert len(descs) >= 6 and len(set(descs)) == len(descs), cat
        assert all(d and d == d.strip().lower() for d in descs), cat


@pytest.mark.parametrize("text, gold", [
    # what a user's wordings need that the task files' did not (issue 21); sentences of our own, not from wordings/
    ("Hand me the fork.", [["Pick", "Fork"]]),
    ("Put the pot on the stove, then pass me the spoon.", [["Pick", "Pot"], ["Put", "Pot", "StoveBurner"],
                                                         ["Pick", "Spoon"]]),
    ("The mug needs to go where I wash the dishes.", [["Pick", "Mug"], ["Put", "Mug", "Sink"]]),
    ("Put the apple where we keep the milk cold.", [["Pick", "Apple"], ["Put", "Apple", "Fridge"]]),
    ("Hide the remote in the box and close the lid.", [["Open", "Box"], ["Pick", "RemoteControl"],
                                                      ["Put", "RemoteControl", "Box"], ["Close", "Box"]]),
    ("Open the fridge, put the egg inside and shut the door.", [["Open", "Fridge"], ["Pick", "Egg"],
                                                               ["Put", "Egg", "Fridge"], ["Close", "Fridge"]]),
    ("Put the box on the little table by my bed.", [["Pick", "Box"], ["Put", "Box", "SideTable"]]),
    ("Leave the remote on the low table in front of the couch.", [["Pick", "RemoteControl"],
                                                                 ["Put", "RemoteControl", "CoffeeTable"]]),
    ("Put the mug on the table.", [["Pick", "Mug"], ["Put", "Mug", "DiningTable"]]),  # a plain table stays one
    ("Bring me the thing I change channels with.", [["Pick", "RemoteControl"]]),
    # a statement's subject names where the thing is, its predicate where it goes
    ("The towel on the bathtub goes on the towel rail.", [["Pick", "Towel"], ["Put", "Towel", "TowelHolder"]]),
    ("The spoon in the mug belongs in the sink.", [["Pick", "Spoon"], ["Put", "Spoon", "Sink"]]),
    # "in there" is not where the object comes from
    ("Open the microwave and put the bread from the plate in there.",
     [["Open", "Microwave"], ["Pick", "Bread"], ["Put", "Bread", "Microwave"]]),
    # a placement taken back at once said where the thing is
    ("There is a pen in the drawer; take it out, put it on the desk and close the drawer.",
     [["Open", "Drawer"], ["Pick", "Pen"], ["Put", "Pen", "Desk"], ["Close", "Drawer"]]),
    ("Someone left the egg on the counter. Put it in the bowl.", [["Pick", "Egg"], ["Put", "Egg", "Bowl"]]),
    # a relative "that" is not a reference; the speaker's own clause is no continuation
    ("The thing that wakes me up goes on the shelf.", [["Pick", "AlarmClock"], ["Put", "AlarmClock", "Shelf"]]),
    ("Put my laptop on the desk so I can charge it there.", [["Pick", "Laptop"], ["Put", "Laptop", "Desk"]]),
    # "that" before more words is a determiner; "stand" is read with its words; dish soap comes in a bottle
    ("Put that little stone figure on the dresser.", [["Pick", "Statue"], ["Put", "Statue", "Dresser"]]),
    ("Leave the remote on the stand under the television.", [["Pick", "RemoteControl"],
                                                            ["Put", "RemoteControl", "TVStand"]]),
    ("Put the dish soap on the counter.", [["Pick", "SoapBottle"], ["Put", "SoapBottle", "CounterTop"]]),
    # a description in a clause that asks for nothing is what a later "it" means
    ("Put the apple in the bowl; the thing I stir my tea with is sticky, so leave it in the sink.",
     [["Pick", "Apple"], ["Put", "Apple", "Bowl"], ["Pick", "Spoon"], ["Put", "Spoon", "Sink"]]),
    # "pull X out of C" takes it from C; "pull it open" / "push it shut" open and close; "hide it in there" does not
    # hide the container in itself
    ("Pull the towel out of the hamper, put it on the towel rail, and close the hamper.",
     [["Open", "LaundryHamper"], ["Pick", "Towel"], ["Put", "Towel", "TowelHolder"], ["Close", "LaundryHamper"]]),
    ("The spatula is in the drawer. Pull it open, lay the spatula on the counter and push the drawer shut.",
     [["Open", "Drawer"], ["Pick", "Spatula"], ["Put", "Spatula", "CounterTop"], ["Close", "Drawer"]]),
    ("My cat keeps batting the thing I write with, so open the box, hide it in there and close it.",
     [["Open", "Box"], ["Pick", "Pen"], ["Put", "Pen", "Box"], ["Close", "Box"]]),
    # "along" a surface is on it; a relative "that's on X" before another place says where it is; a generic head
    # is described, and a noun in its description does not name it
    ("Move the kettle along the counter.", [["Pick", "Kettle"], ["Put", "Kettle", "CounterTop"]]),
    ("Move the vase that's on the shelf over to the coffee table.", [["Pick", "Vase"],
                                                                   ["Put", "Vase", "CoffeeTable"]]),
    ("Leave the mug that's on the desk by the sink.", [["Pick", "Mug"], ["Put", "Mug", "Desk"]]),  # no 2nd place
    ("Put the scrubby thing I wash the plates with on the shelf.", [["Pick", "DishSponge"],
                                                                    ["Put", "DishSponge", "Shelf"]]),
    # "it" after a receptacle and its landmark is the receptacle
    ("Put the cup in the cabinet next to the fridge and close it.",
     [["Open", "Cabinet"], ["Pick", "Cup"], ["Put", "Cup", "Cabinet"], ["Close", "Cabinet"]]),
    # only a place to go: after a request, or with a direction; a place between commas says where the thing is
    ("The mug from the cabinet, onto the desk please.", [["Pick", "Mug"], ["Put", "Mug", "Desk"]]),
    ("I need the spoon out of the drawer and in the bowl.", [["Pick", "Spoon"], ["Put", "Spoon", "Bowl"]]),
    ("My keys, still on the desk, should go in the box.", [["Pick", "KeyChain"], ["Put", "KeyChain", "Box"]]),
    # a description among the 6 openable kinds (a z over 6 cosines cannot reach MIN_Z)
    ("Open the thing that keeps the butter cold and put the apple in it.",
     [["Open", "Fridge"], ["Pick", "Apple"], ["Put", "Apple", "Fridge"]]),
    # "it" is the thing talked about, not the place it lies in; "the bottle" is the soap bottle just named
    ("I'm done with the pen that's lying in the box. Put it on the desk.", [["Pick", "Pen"], ["Put", "Pen", "Desk"]]),
    ("The hand soap is on the toilet. Move the bottle to the sink.",
     [["Pick", "SoapBottle"], ["Put", "SoapBottle", "Sink"]]),
    ("The spoon on the plate is dirty, so it goes in the sink.", [["Pick", "Spoon"], ["Put", "Spoon", "Sink"]]),
    # "at the end of" is a landmark; the relative "that" after a place is no pronoun
    ("Put the remote on the little table at the end of the couch.",
     [["Pick", "RemoteControl"], ["Put", "RemoteControl", "SideTable"]]),
    ("I want the thing on my wrist that tells the time inside the drawer.",
     [["Pick", "Watch"], ["Put", "Watch", "Drawer"]]),
    # cue words: a word (up to its ending) that only one category's label, uses and synonyms have
    ("Put the thing I dust the shelves with in the drawer.", [["Pick", "Cloth"], ["Put", "Cloth", "Drawer"]]),
    ("Move the leafy thing to the counter.", [["Pick", "Lettuce"], ["Put", "Lettuce", "CounterTop"]]),
    ("Bring the scrubbing thing from the sink to the counter.",
     [["Pick", "DishSponge"], ["Put", "DishSponge", "CounterTop"]]),
    ("Put the little ornament on the shelf.", [["Pick", "Statue"], ["Put", "Statue", "Shelf"]]),
    ("Take the thing I browse the web on to the desk.", [["Pick", "Laptop"], ["Put", "Laptop", "Desk"]]),
    # round 2 (the dev half of authors c, d, e): a dash is a colon, and the place may come first; a bare place
    # after something was said is where it goes; "it's in the drawer" and "X is in R" say where a thing is;
    # "find me X"; past participles and a verb without its object; a plain place before a direction is a
    # source; broad words read with their phrase; a description's own nouns are not what it names
    ("desk - the pen from the shelf", [["Pick", "Pen"], ["Put", "Pen", "Desk"]]),
    ("sofa: the pillow from the armchair", [["Pick", "Pillow"], ["Put", "Pillow", "Sofa"]]),
    ("dresser for my watch, it's on the desk", [["Pick", "Watch"], ["Put", "Watch", "Dresser"]]),
    ("the mug on the counter, sink pls", [["Pick", "Mug"], ["Put", "Mug", "Sink"]]),
    ("my keys are on the sofa, desk please", [["Pick", "KeyChain"], ["Put", "KeyChain", "Desk"]]),
    ("Bring me the pen, it's in the drawer.", [["Pick", "Pen"]]),
    ("Grab the apple, open the fridge and put it inside.",
     [["Open", "Fridge"], ["Pick", "Apple"], ["Put", "Apple", "Fridge"]]),
    ("Find me the keys.", [["Pick", "KeyChain"]]),
    ("I'd like the book taken off the desk and left on the shelf.", [["Pick", "Book"], ["Put", "Book", "Shelf"]]),
    ("Put the apple in the bowl, and that bowl then put on the counter.",
     [["Pick", "Apple"], ["Put", "Apple", "Bowl"], ["Pick", "Bowl"], ["Put", "Bowl", "CounterTop"]]),
    ("I'd like the towel on the bathtub moved over onto the towel rail.",
     [["Pick", "Towel"], ["Put", "Towel", "TowelHolder"]]),
    ("Put the box with tissues for my nose on the desk.", [["Pick", "TissueBox"], ["Put", "TissueBox", "Desk"]]),
    ("Put my wrist clock on the dresser.", [["Pick", "Watch"], ["Put", "Watch", "Dresser"]]),
    ("The card is in the box; leave it on the desk.", [["Pick", "CreditCard"], ["Put", "CreditCard", "Desk"]]),
    ("Put the pen in the cup, and the card that is in the box, leave it on the desk.",
     [["Pick", "Pen"], ["Put", "Pen", "Cup"], ["Pick", "CreditCard"], ["Put", "CreditCard", "Desk"]]),
    ("Lift the kettle from the stove up onto the shelf.", [["Pick", "Kettle"], ["Put", "Kettle", "Shelf"]]),
    ("Put the thing I scrub the pots with on the shelf.", [["Pick", "DishSponge"], ["Put", "DishSponge", "Shelf"]]),
    ("I keep losing the thing I unlock the door with, so put it in the box.",
     [["Pick", "KeyChain"], ["Put", "KeyChain", "Box"]]),
    ("the cushion from the armchair, up on the sofa.", [["Pick", "Pillow"], ["Put", "Pillow", "Sofa"]]),
    # round 3 (the dev half again): "in R there's X" says where X is; a verbless "drawer shut after" and "lid
    # open" are states to leave things in, a bare "shut" closes the last thing that opens; a Close of what was
    # never opened opens it before the Pick (checker); descriptions with a generic head also meet usage_bank
    ("in the fridge there's an egg, put it on the counter. fridge shut after",
     [["Open", "Fridge"], ["Pick", "Egg"], ["Put", "Egg", "CounterTop"], ["Close", "Fridge"]]),
    ("pen into the box, lid open then shut", [["Open", "Box"], ["Pick", "Pen"], ["Put", "Pen", "Box"],
                                             ["Close", "Box"]]),
    ("cabinet - the mug out of it and onto the desk, close it after",
     [["Open", "Cabinet"], ["Pick", "Mug"], ["Put", "Mug", "Desk"], ["Close", "Cabinet"]]),
    ("the apple is in the fridge, I'd like it on the table. open, grab, shut the fridge",  # a bare "open": not bound
     [["Open", "Fridge"], ["Pick", "Apple"], ["Put", "Apple", "DiningTable"], ["Close", "Fridge"]]),
    ("Put the one with the black spice on the table.",
     [["Pick", "PepperShaker"], ["Put", "PepperShaker", "DiningTable"]]),
    # a place described by its own clause up to a stranded preposition, by its label ("telly" -> television)
    ("Leave my keys on the thing the telly sits on.", [["Pick", "KeyChain"], ["Put", "KeyChain", "TVStand"]]),
    ("the book I'm reading, off the desk onto the shelf", [["Pick", "Book"], ["Put", "Book", "Shelf"]]),
    ("To keep the coffee table clear, put the remote in the box.",  # a purpose clause asks nothing
     [["Pick", "RemoteControl"], ["Put", "RemoteControl", "Box"]]),
    ("Open the place where we keep the milk cold and put the egg inside.",
     [["Open", "Fridge"], ["Pick", "Egg"], ["Put", "Egg", "Fridge"]]),
    ("The little table by my bed should have the book on it.", [["Pick", "Book"], ["Put", "Book", "SideTable"]]),
    ("drawer: the cloth by the tub that i dry my hands with", [["Pick", "Cloth"], ["Put", "Cloth", "Drawer"]]),
    ("the scrubby thing by the sink that I do the pans with, shelf please",
     [["Pick", "DishSponge"], ["Put", "DishSponge", "Shelf"]]),
])
def test_rule_planner_reads_what_users_say(rule, text, gold):
    assert plan_instruction(rule, text).gold() == gold


def test_heldout_wordings_cover_every_task_and_level_once_per_author(tasks):
    from hitmem_cli.bench.heldout import load_wordings, split

    dyna = [t for t in tasks if t.benchmark_version == 3]
    words = load_wordings(task_ids=[t.id for t in dyna])
    assert {w.author for w in words} == set(AUTHORS)
    for author in AUTHORS:
        assert sorted((w.task, w.level) for w in words if w.author == author) == \
            sorted((t.id, lv) for t in dyna for lv in LEVELS)
    halves = split(w.task for w in words)
    assert sorted(halves.values()).count("dev") == sorted(halves.values()).count("test") == len(dyna) // 2
    own = {" ".join(getattr(t.instructions, lv).lower().split()) for t in tasks for lv in LEVELS}
    same = [w for w in words if w.text.lower() in own]  # the canonical "Pick up the X and put it on the Y, ..."
    assert {w.level for w in same} <= {"clear"} and len(same) == 23  # of 360 clear ones; no medium or vague one


def test_heldout_figures_of_the_rule_planner(tasks, rule):
    from hitmem_cli.bench.heldout import heldout_accuracy, load_wordings

    dyna = [t for t in tasks if t.benchmark_version == 3]
    words = load_wordings(task_ids=[t.id for t in dyna])
    test = heldout_accuracy(rule, dyna, words, "test")
    assert {lv: round(s["exact"], 3) for lv, s in test.items()} == HELDOUT_TEST_EXACT
    assert {s["n"] for s in test.values()} == {180} and {s["tasks"] for s in test.values()} == {36}
    assert all(set(s["by_author"]) == set(AUTHORS) for s in test.values())


def test_heldout_wordings_bad_files(tmp_path, rule, tasks):
    from hitmem_cli.bench.heldout import heldout_accuracy, load_wordings

    with pytest.raises(PlannerError, match="no held-out wordings"):
        load_wordings(tmp_path)
    f = tmp_path / "x.yaml"
    for body, needle in (("{task: a}", "expected a list"),
                         ("- {task: nope, level: clear, text: hi}", "entry 0: unknown task 'nope'"),
                         ("- {task: kitchen_1_v3_t1, level: loud, text: hi}", "level 'loud'"),
                         ("- {task: kitchen_1_v3_t1, level: clear, text: ' '}", "empty text"),
                         ("- {task: kitchen_1_v3_t1, level: clear}", "exactly the keys")):
        f.write_text(body + "\n")
        with pytest.raises(PlannerError, match=needle) as e:
            load_wordings(tmp_path, task_ids=["kitchen_1_v3_t1"])
        assert str(f) in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(PlannerError, match="half 'train'"):
        heldout_accuracy(rule, tasks, [], "train")


def test_heldout_halves_as_task_selectors_and_wordings_in_a_suite(tmp_path, monkeypatch, tasks):
    """``--tasks heldout-test`` (and ``heldout-dev``) selects one half's Dyna v2 tasks; an ablation variant with
    ``wordings: author_a`` runs those tasks with that author's wording at its level, the rest of the task as it is."""
    from hitmem_cli.bench import suites
    from hitmem_cli.bench.heldout import load_wordings, with_wordings
    from hitmem_cli.bench.runner import load_tasks

    test, dev = load_tasks("heldout-test"), load_tasks("heldout-dev")
    v2 = {t.id for t in tasks if t.benchmark_version == 3}
    assert len(test) == len(dev) == 36 and {t.id for t in test} | {t.id for t in dev} == v2
    assert not {t.id for t in test} & {t.id for t in dev}
    words = {w.task: w.text for w in load_wordings() if (w.author, w.level) == ("author_b", "vague")}
    got = with_wordings(test[:3], "author_b", "vague")
    assert [t.instructions.vague for t in got] == [words[t.id] for t in test[:3]]
    assert [(t.id, t.instructions.clear, t.subgoals) for t in got] == [(t.id, t.instructions.clear, t.subgoals)
                                                                        for t in test[:3]]
    with pytest.raises(PlannerError, match="no author 'author_z'"):
        with_wordings(test, "author_z", "vague")
    with pytest.raises(PlannerError, match="wrote no vague wording for task 'smoke_kitchen'"):
        with_wordings(load_tasks("smoke_kitchen"), "author_a", "vague")

    seen = {}
    monkeypatch.setattr("hitmem_cli.bench.runner.run",
                        lambda method, ts, out, **kw: seen.setdefault(Path(out).name, [t.instructions.medium
                                                                                      for t in ts]))
    monkeypatch.setattr(suites, "suite_table", lambda root: type("T", (), {"markdown": lambda self, **k: ""})())
    suite = suites.load_suite("descriptions-heldout")
    suites.run_suite(suite, tmp_path, tasks="bedroom_1_v3_t1")
    medium_a = next(w.text for w in load_wordings() if (w.task, w.author, w.level) ==
                    ("bedroom_1_v3_t1", "author_a", "medium"))
    assert seen["rule_medium_author_a"] == [medium_a] != seen["rule_medium"]
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nvariants:\n  - {name: a, instructions: vague, wordings: author_z}\n")
    with pytest.raises(HitmemError, match=r"bad.yaml: variants\[0\].wordings: no author 'author_z'"):
        suites.load_suite(str(bad))


def test_plan_accuracy_prints_the_dev_half_misses_never_the_test_half(tmp_path, capsys):
    from hitmem_cli.bench.heldout import split
    from hitmem_cli.cli import main
    from hitmem_cli.plan_cmd import parse_accuracy_report

    ids = ["kitchen_1_v3_t1", "kitchen_1_v3_t2"]
    halves = split(ids)
    (tmp_path / "me.yaml").write_text("".join(f"- {{task: {t}, level: vague, text: 'Do the thing, you know.'}}\n"
                                              for t in ids))
    r = parse_accuracy_report(",".join(ids), levels=("vague",), wordings=tmp_path)
    assert r["heldout"]["authors"] == ["me"]
    for half in ("dev", "test"):
        assert r["heldout"][half]["vague"]["n"] == list(halves.values()).count(half)
        assert r["heldout"][half]["vague"]["exact"] == 0.0
    assert "misses" in r["heldout"]["dev"]["vague"] and "misses" not in r["heldout"]["test"]["vague"]
    with pytest.raises(SystemExit) as e:
        main(["plan-accuracy", "--tasks", "smoke"])  # no wordings for these tasks: no held-out part
    out = capsys.readouterr().out
    assert e.value.code == 0 and "held out" not in out


def test_few_shot_examples_are_valid_plans_and_not_benchmark_text(tasks):
    texts = {getattr(t.instructions, lv).lower() for t in tasks for lv in LEVELS}
    for text, plan in FEW_SHOT:
        assert text.lower() not in texts
        assert [s.gold() for s in check_plan(plan)[0]] == plan  # already checked plans
        assert [s.gold() for s in parse_reply(json.dumps({"subgoals": plan}))] == plan
    msgs = build_messages("hello")
    assert len(msgs) == 2 + 2 * len(FEW_SHOT) and msgs[-1]["content"] == "hello"


# ---- CLI helpers -----------------------------------------------------------------------------------------------

def test_plan_cmd_helpers(rule):
    from hitmem_cli.plan_cmd import accuracy_lines, parse_accuracy_report, plan_text

    got = plan_text("Put the kettle away in the cabinet and close it afterwards.", rule)
    assert got["subgoals"] == [["Open", "Cabinet"], ["Pick", "Kettle"], ["Put", "Kettle", "Cabinet"],
                               ["Close", "Cabinet"]]
    assert got["described"][0] == "<Open, Cabinet>" and len(got["repairs"]) == 1 and got["error"] == ""
    gold = plan_text("ignored", "oracle", task="kitchen_3_t1")
    assert gold["subgoals"][0] == ["Open", "Fridge"] and gold["planner"] == "oracle"
    rep = parse_accuracy_report("smoke", rule)
    assert rep["tasks"] == 4 and set(rep["levels"]) == set(LEVELS)
    assert rep["levels"]["clear"]["exact"] == 1.0 and rep["levels"]["clear"]["misses"] == []
    assert len(accuracy_lines(rep)) == 2 + len(LEVELS)
    with pytest.raises(PlannerError, match="unknown level"):
        parse_accuracy_report("smoke", rule, levels=("fuzzy",))


# ---- honesty: planning never sees the simulator ----------------------------------------------------------------

ALLOWED = ("hitmem_cli.vocabulary", "hitmem_cli.perception.embeddings", "hitmem_cli.errors", "hitmem_cli.registry")


def test_planning_imports_only_vocabulary_encoder_and_plumbing():
    files = sorted(PLANNING.glob("*.py"))
    assert {f.name for f in files} >= {"__init__.py", "types.py", "rule.py", "oracle.py", "llm.py", "checker.py"}
    for path in files:
        for node in ast.walk(ast.parse(path.read_text())):
            mods = []
            if isinstance(node, ast.ImportFrom):
                if node.level:  # relative: must stay inside the package
                    assert node.level == 1, f"{path.name}: relative import leaves planning"
                    continue
                mods = [node.module or ""]
            elif isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            for m in mods:
                assert "sim" not in m.split("."), f"{path.name} imports {m}"
                if m.startswith("hitmem_cli"):
                    assert m in ALLOWED or m.startswith("hitmem_cli.planning"), f"{path.name} imports {m}"
    code = ("import sys, hitmem_cli.planning, hitmem_cli.planning.rule, hitmem_cli.planning.llm\n"
            "heavy = [m for m in ('mujoco', 'torch', 'sentence_transformers', 'hitmem_cli.sim', 'hitmem_cli.bench')"
            " if m in sys.modules]\n"
            "assert not heavy, heavy")
    subprocess.run([sys.executable, "-c", code], check=True, env={**os.environ, "PYTHONWARNINGS": "ignore"})


def test_plan_dump_counts_the_plans_a_planner_change_touches(encoder):
    import importlib.util

    spec = importlib.util.spec_from_file_location("plan_dump", Path(__file__).resolve().parent.parent / "tools"
                                                  / "plan_dump.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    plans = tool.dump("smoke")
    assert len(plans) == 4 * 3 and all(k.count("|") == 1 for k in plans)  # no Dyna v2 task: no held-out wording
    key = next(k for k in plans if k.endswith("|vague"))
    changed = {**plans, key: {**plans[key], "raw": "something else"}}
    assert tool.compare(plans, changed) == ["task file clear: 4 same, 0 differ", "task file medium: 4 same, 0 differ",
                                            "task file vague: 3 same, 1 differ"]


def test_cue_words_count_for_the_one_category_that_has_them():
    from hitmem_cli.planning.lexicon import candidates, cue_hits

    objects = candidates("object")
    hits = dict(zip(objects, cue_hits("the thing I put cut flowers in", objects), strict=True))
    # "put" and "thing" are no cues; "cut" is the knife's alone (its use: "to cut and chop food"): MiniLM decides
    assert {c: v for c, v in hits.items() if v} == {"Vase": 1, "Knife": 1}
    assert not cue_hits("something to eat with", objects).any()  # bowl, plate, fork, spoon all eat
    assert not cue_hits("a break", objects).any()  # not the egg's "breakfast"
    hits = dict(zip(objects, cue_hits("the scrubbing thing", objects), strict=True))
    assert hits["DishSponge"] == 1 and sum(hits.values()) == 1  # "scrubbing" ~ "scrubber"
