"""The LLM planner: few-shot prompting of an OpenAI-compatible chat endpoint, as in the paper's planning step.

The paper parses the instruction with GPT-4o into structured sub-goals using a few-shot prompt (appendix "Prompts
of LLM Planning"; its figure is missing from the source, so the prompt here is our own). This module talks to any
server that speaks ``POST {base_url}/chat/completions`` (OpenAI, vLLM, llama.cpp, Ollama's OpenAI endpoint ...)
with the standard library only (``urllib``), at ``temperature: 0``.

Configuration: ``base_url`` / ``model`` / ``api_key`` arguments, else the environment: ``HITMEM_LLM_BASE_URL``
(then ``OPENAI_BASE_URL``), ``HITMEM_LLM_MODEL``, ``HITMEM_LLM_API_KEY`` (then ``OPENAI_API_KEY``). A missing base
URL or model is a ``PlannerError`` naming the option and the variable; the key is optional (local servers).

Prompt: a system message with the four verbs and their arity, the category vocabulary in three groups (objects
that can be picked up, receptacles, containers that open), the open-state convention of the task files, and the
answer format ``{"subgoals": [["Pick", "Book"], ["Put", "Book", "Sofa"]]}``; then six worked examples as
user / assistant turns (written for this module, not taken from the benchmark); then the instruction.

Reading the answer: code fences and text around the JSON are tolerated (the first JSON object or list that
decodes is used); a bare list of sub-goals, ``{"subgoals": ...}`` (or ``plan`` / ``steps``), dict items
(``{"verb": "Pick", "object": "Book"}``) and ``"<Pick, Book>"`` strings are all accepted; category names are
matched case- and space-insensitively and through the rule planner's synonym lexicon ("refrigerator" ->
Fridge). ``["Pick", X, S]`` (the paper's <Pick, Apple, Table> form) keeps S as the ``source`` hint. Verbs, arity,
categories and placement are then validated (``checker.validate``; an unknown category gets a did-you-mean).

Recording and replay (``cache`` or ``HITMEM_LLM_CACHE``, ``--llm-cache FILE`` on the commands): a JSON-lines
file of the endpoint's answers, one line per request, keyed by the SHA-256 of the request body (model, messages,
temperature). A request already in the file is answered from it without a connection; a new one goes to the
endpoint and its answer is appended (one ``write`` per line, so workers can share the file; a torn last line is
skipped). With a cache and no base URL the planner only replays: a request not recorded is an error naming the
file, and the model, when not given, is the file's own when it records one model. So an LLM row of Table 6 re-runs
offline, answer for answer, once it has been recorded. Every answer with text is recorded, one the parser rejects
included (its retry is another request, and a replay takes the same turns); HTTP errors and timeouts are not.

Failure handling: timeouts, connection errors, HTTP 5xx / 408 / 429 and malformed or invalid answers are retried
``retries`` times (an invalid answer is retried with the validation error added to the conversation); other HTTP
4xx (bad key, unknown model) are not retried. When every attempt failed: with a ``fallback`` planner, its plan
is returned with ``error`` saying what went wrong; without one, a one-line ``PlannerError`` is raised. No
exception other than ``PlannerError`` leaves ``plan``.
"""

from __future__ import annotations

import hashlib
import http.client
import json
import os
import re
import time
import urllib.error
import urllib.parse
import urllib.request

from hitmem_cli.vocabulary import CATEGORIES, suggest

from .checker import validate
from .types import ARITY, VERBS, Plan, PlannerError, SubGoal

ENV_BASE_URL = ("HITMEM_LLM_BASE_URL", "OPENAI_BASE_URL")
ENV_MODEL = ("HITMEM_LLM_MODEL",)
ENV_API_KEY = ("HITMEM_LLM_API_KEY", "OPENAI_API_KEY")
ENV_CACHE = ("HITMEM_LLM_CACHE",)

FEW_SHOT: list[tuple[str, list[list[str]]]] = [
    ("Grab the apple from the dining table and drop it in the bowl.",
     [["Pick", "Apple"], ["Put", "Apple", "Bowl"]]),
    ("Please put the potato in the refrigerator and shut it afterwards.",
     [["Open", "Fridge"], ["Pick", "Potato"], ["Put", "Potato", "Fridge"], ["Close", "Fridge"]]),
    ("I'll read in bed tonight, so my novel should be waiting on the nightstand.",
     [["Pick", "Book"], ["Put", "Book", "SideTable"]]),
    ("Could you hand me the thing that wakes me up in the morning?",
     [["Pick", "AlarmClock"]]),
    ("Toss the hand towel into the hamper and leave the hamper open.",
     [["Open", "LaundryHamper"], ["Pick", "HandTowel"], ["Put", "HandTowel", "LaundryHamper"]]),
    ("Put the pen in the box, then move the box over to the desk.",
     [["Pick", "Pen"], ["Put", "Pen", "Box"], ["Pick", "Box"], ["Put", "Box", "Desk"]]),
]


def _env(names: tuple[str, ...]) -> str | None:
    for n in names:
        v = os.environ.get(n, "").strip()
        if v:
            return v
    return None


def system_prompt() -> str:
    """The system message: verbs, vocabulary, conventions and the answer format."""
    objects = ", ".join(c for c, i in CATEGORIES.items() if i.pickupable)
    receptacles = ", ".join(c for c, i in CATEGORIES.items() if i.receptacle)
    openable = ", ".join(c for c, i in CATEGORIES.items() if i.openable)
    return f"""You are the task planner of a household robot. Turn the user's instruction into a sequence of sub-goals.

Sub-goals are JSON lists:
  ["Pick", Object]             pick the object up and hold it (the robot holds one object at a time)
  ["Put", Object, Receptacle]  put the held object on or in the receptacle
  ["Open", Container]          open a container
  ["Close", Container]         close a container

Use only these category names, spelled exactly as written:
  Objects that can be picked up: {objects}
  Receptacles (things objects go on or in): {receptacles}
  Containers that open and close: {openable}

Rules:
- Every Put comes right after the Pick of the same object. Pick one object at a time.
- A Put into a container, or a Pick from one, opens it on the way. Add ["Open", C] only when the instruction
  cares about C being open or closed (open it, close it afterwards, leave it open, don't leave it open); then
  ["Open", C] comes first, before the Pick of the object that goes in or comes out.
- "Hold", "keep it in hand", "I'll need X" without a place: end with ["Pick", X] and no Put.
- Descriptions ("the thing I read at night", "something to sit on") stand for a category: choose the closest.
- Rooms are not receptacles. Do not add navigation, search or explanations.

Answer with JSON only, in this form: {{"subgoals": [["Pick", "Book"], ["Put", "Book", "Sofa"]]}}"""


def build_messages(instruction: str) -> list[dict]:
    """System prompt, the few-shot turns, then the instruction."""
    msgs = [{"role": "system", "content": system_prompt()}]
    for text, plan in FEW_SHOT:
        msgs.append({"role": "user", "content": text})
        msgs.append({"role": "assistant", "content": json.dumps({"subgoals": plan})})
    msgs.append({"role": "user", "content": instruction})
    return msgs


# ---- reading the answer -----------------------------------------------------------------------------------------


class _BadReply(Exception):
    """The model answered, but not with a usable plan (retried with the reason as feedback)."""


def _category_table() -> dict[str, str]:
    from .lexicon import LEXICON

    table = {"".join(words): cat for words, cat in LEXICON.items()}
    for name, info in CATEGORIES.items():
        table[name.lower()] = name
        table[info.text.replace(" ", "").lower()] = name
    return table


_CATEGORY_KEYS: dict[str, str] | None = None


def resolve_category(name) -> str:
    """A category name from the model: exact, else case / space / synonym-insensitive; unknown -> _BadReply."""
    global _CATEGORY_KEYS
    if not isinstance(name, str) or not name.strip():
        raise _BadReply(f"category {name!r} is not a name")
    if name in CATEGORIES:
        return name
    if _CATEGORY_KEYS is None:
        _CATEGORY_KEYS = _category_table()
    key = re.sub(r"[^a-z0-9]", "", name.lower())
    if key in _CATEGORY_KEYS:
        return _CATEGORY_KEYS[key]
    raise _BadReply(f"unknown category '{name}'.{suggest(name, CATEGORIES)}")


def extract_json(text: str):
    """The first JSON object or list in ``text`` (inside a ``` fence when there is one)."""
    chunks = [m.group(1) for m in re.finditer(r"```[a-zA-Z]*\s*(.*?)```", text, re.S)] + [text]
    dec = json.JSONDecoder()
    for chunk in chunks:
        for i, ch in enumerate(chunk):
            if ch in "{[":
                try:
                    obj, _ = dec.raw_decode(chunk, i)
                except ValueError:
                    continue
                except RecursionError:  # json decodes nested arrays recursively
                    raise _BadReply("the JSON is nested too deeply") from None
                if isinstance(obj, (dict, list)) and obj:
                    return obj
    raise _BadReply("no JSON plan in the answer")


_ANGLE = re.compile(r"^\s*[<(\[]?\s*([A-Za-z]+)\s*[,(]\s*(.*?)\s*[>)\]]?\s*$")


def _item_fields(item) -> list:
    if isinstance(item, dict):
        verb = item.get("verb") or item.get("action") or item.get("op")
        obj = item.get("object") or item.get("obj") or item.get("target_object") or item.get("arg")
        rec = item.get("receptacle") or item.get("target") or item.get("destination")
        return [verb, obj] + ([rec] if rec else [])
    if isinstance(item, str):
        m = _ANGLE.match(item)
        if not m:
            raise _BadReply(f"sub-goal {item!r} is not a list")
        return [m.group(1), *[a.strip().strip("'\"") for a in m.group(2).split(",") if a.strip()]]
    if isinstance(item, (list, tuple)):
        return list(item)
    raise _BadReply(f"sub-goal {item!r} is not a list")


def parse_reply(text: str) -> list[SubGoal]:
    """Sub-goals from the model's answer text; ``_BadReply`` (with the reason) when it is not a valid plan."""
    obj = extract_json(text)
    if isinstance(obj, dict):
        seq = next((obj[k] for k in ("subgoals", "sub_goals", "plan", "steps") if k in obj), None)
        if seq is None:
            raise _BadReply("the JSON has no 'subgoals' list")
    else:
        seq = obj
    if isinstance(seq, list) and seq and isinstance(seq[0], str) and seq[0] in VERBS:
        seq = [seq]  # a single sub-goal
    if not isinstance(seq, list) or not seq:
        raise _BadReply("'subgoals' is not a non-empty list")
    out = []
    for item in seq:
        fields = _item_fields(item)
        if not fields or not isinstance(fields[0], str):
            raise _BadReply(f"sub-goal {item!r} has no verb")
        verb = fields[0].strip().capitalize()
        if verb not in VERBS:
            raise _BadReply(f"unknown verb '{fields[0]}' in {item!r}.{suggest(verb, VERBS)} Allowed: "
                            f"{', '.join(VERBS)}")
        args = [resolve_category(a) for a in fields[1:]]
        source = None
        if verb == "Pick" and len(args) == 2:  # <Pick, Apple, DiningTable>: where it is
            args, source = args[:1], args[1]
        if len(args) != ARITY[verb]:
            raise _BadReply(f"{verb} takes {ARITY[verb]} argument{'s' if ARITY[verb] > 1 else ''}: {item!r}")
        sg = SubGoal(verb, args[0], args[1] if verb == "Put" else None, source=source)
        try:
            validate(sg)
        except PlannerError as e:
            raise _BadReply(str(e)) from None
        out.append(sg)
    return out


# ---- the planner ------------------------------------------------------------------------------------------------


class _Retryable(Exception):
    pass


class _Fatal(Exception):
    pass


def _one_line(text: str, limit: int = 200) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def set_llm_cache(path) -> None:
    """What ``--llm-cache FILE`` does: set ``HITMEM_LLM_CACHE`` (pool and Ray workers inherit it), after checking
    that the file can be a recording (one line naming it when not)."""
    from pathlib import Path

    ReplyCache(path)
    os.environ[ENV_CACHE[0]] = str(Path(path).expanduser().resolve())


def llm_configured() -> bool:
    """Whether the LLM planner has an endpoint or a recording to answer from (the environment's)."""
    return bool(_env(ENV_BASE_URL) or _env(ENV_CACHE))


class ReplyCache:
    """The recorded answers of an endpoint (module docstring, "Recording and replay"): ``path`` a JSON-lines file
    of ``{"key", "model", "request", "content"}``; a missing file is an empty cache, created on the first answer."""

    def __init__(self, path):
        from pathlib import Path

        self.path = Path(path).expanduser()
        if self.path.is_dir():
            raise PlannerError(f"LLM cache {self.path}: is a folder, not a file")
        if not self.path.parent.is_dir():
            raise PlannerError(f"LLM cache {self.path}: no such folder {self.path.parent}")
        self._answers: dict[str, str] = {}
        self.models: set[str] = set()
        self._read()

    @staticmethod
    def key(body: dict) -> str:
        return hashlib.sha256(json.dumps(body, sort_keys=True, ensure_ascii=False).encode("utf-8")).hexdigest()

    def _read(self) -> None:
        if not self.path.exists():
            return
        try:
            text = self.path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as e:
            raise PlannerError(f"LLM cache {self.path}: cannot read it: {_one_line(e)}") from None
        lines = text.splitlines()
        for n, line in enumerate(lines, 1):
            try:
                rec = json.loads(line)
                key, content, model = rec["key"], rec["content"], rec["model"]
            except (ValueError, KeyError, TypeError):
                if n == len(lines) and not text.endswith("\n"):
                    continue  # a torn last line: an answer that was being written when a run was killed
                raise PlannerError(f"LLM cache {self.path}: line {n} is not a recorded answer") from None
            self._answers[key] = content
            self.models.add(model)

    def get(self, body: dict) -> str | None:
        key = self.key(body)
        if key not in self._answers:
            self._read()  # another worker may have recorded it since
        return self._answers.get(key)

    def put(self, body: dict, content: str) -> None:
        key = self.key(body)
        line = json.dumps({"key": key, "model": body["model"], "request": body, "content": content},
                          ensure_ascii=False) + "\n"
        try:
            fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
            try:
                os.write(fd, line.encode("utf-8"))
            finally:
                os.close(fd)
        except OSError as e:
            raise PlannerError(f"LLM cache {self.path}: cannot write it: {_one_line(e)}") from None
        self._answers[key] = content
        self.models.add(body["model"])


class LLMPlanner:
    """Sub-goals from an OpenAI-compatible chat endpoint (module docstring: prompt, parsing, failure handling).

    ``fallback``: a planner (or a registered planner name such as ``"rule"``) used when the LLM fails.
    ``retry_delay_s``: pause before retry k (k x this many seconds).
    """

    name = "llm"

    def __init__(self, base_url: str | None = None, model: str | None = None, api_key: str | None = None, *,
                 timeout_s: float = 30.0, retries: int = 2, fallback=None, retry_delay_s: float = 0.5,
                 cache=None):
        self.base_url = (base_url or _env(ENV_BASE_URL) or "").strip().rstrip("/")
        self.model = (model or _env(ENV_MODEL) or "").strip()
        self.api_key = api_key if api_key is not None else _env(ENV_API_KEY)
        cache = cache if cache is not None else _env(ENV_CACHE)
        self.cache = ReplyCache(cache) if cache else None
        if not self.base_url and self.cache is None:
            raise PlannerError("LLM planner: no base URL: pass base_url (e.g. http://localhost:8000/v1) or set "
                               "HITMEM_LLM_BASE_URL (or OPENAI_BASE_URL), or replay a recording (--llm-cache FILE)")
        parsed = urllib.parse.urlparse(self.base_url)
        if self.base_url and (parsed.scheme not in ("http", "https") or not parsed.netloc):
            raise PlannerError(f"LLM planner: base_url '{self.base_url}' is not an http(s) URL")
        if not self.model and not self.base_url and len(self.cache.models) == 1:
            self.model = next(iter(self.cache.models))  # replay: the recording's own model
        if not self.model:
            known = f" (the recording has {', '.join(sorted(self.cache.models))})" if self.cache and \
                self.cache.models else ""
            raise PlannerError(f"LLM planner: no model: pass model or set HITMEM_LLM_MODEL{known}")
        if timeout_s <= 0:
            raise PlannerError(f"LLM planner: timeout_s must be > 0, got {timeout_s}")
        if retries < 0:
            raise PlannerError(f"LLM planner: retries must be >= 0, got {retries}")
        self.timeout_s = float(timeout_s)
        self.retries = int(retries)
        self.retry_delay_s = float(retry_delay_s)
        if isinstance(fallback, str):
            from . import make_planner

            fallback = make_planner(fallback)
        self.fallback = fallback
        loopback = parsed.hostname in ("127.0.0.1", "localhost", "::1")
        handlers = [urllib.request.ProxyHandler({})] if loopback else []
        self._opener = urllib.request.build_opener(*handlers)

    @property
    def url(self) -> str:
        return self.base_url + "/chat/completions" if self.base_url else f"the recording {self.cache.path}"

    def request_body(self, messages: list[dict]) -> dict:
        return {"model": self.model, "messages": messages, "temperature": 0}

    def _post(self, messages: list[dict]) -> str:
        """One chat completion: the answer text (from the recording when it has it), or _Retryable / _Fatal with a
        one-line reason."""
        body = self.request_body(messages)
        if self.cache is not None:
            content = self.cache.get(body)
            if content is not None:
                return content
            if not self.base_url:
                raise _Fatal(f"this request is not in the recording {self.cache.path} (record it with the "
                             "endpoint configured)")
        content = self._ask(body)
        if self.cache is not None:
            self.cache.put(body, content)
        return content

    def _ask(self, body: dict) -> str:
        """POST one request body to the endpoint: the answer text, or _Retryable / _Fatal / _BadReply."""
        data = json.dumps(body).encode("utf-8")
        headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        req = urllib.request.Request(self.url, data=data, headers=headers, method="POST")
        try:
            with self._opener.open(req, timeout=self.timeout_s) as resp:
                raw = resp.read()
        except urllib.error.HTTPError as e:
            try:
                body = e.read().decode("utf-8", "replace")
            except Exception:  # noqa: BLE001 - the body is only for the message
                body = ""
            msg = f"HTTP {e.code} {e.reason}" + (f": {_one_line(body, 120)}" if body.strip() else "")
            raise (_Retryable if e.code >= 500 or e.code in (408, 429) else _Fatal)(msg) from None
        except TimeoutError:
            raise _Retryable(f"no answer within {self.timeout_s:g} s") from None
        except urllib.error.URLError as e:
            if isinstance(e.reason, TimeoutError):
                raise _Retryable(f"no answer within {self.timeout_s:g} s") from None
            raise _Retryable(f"cannot connect: {_one_line(e.reason)}") from None
        except (http.client.HTTPException, ConnectionError, OSError) as e:
            raise _Retryable(f"connection failed: {type(e).__name__}: {_one_line(e)}") from None
        try:
            doc = json.loads(raw.decode("utf-8", "replace"))
            content = doc["choices"][0]["message"]["content"]
        except (ValueError, KeyError, IndexError, TypeError):
            raise _BadReply(f"not a chat completion: {_one_line(raw.decode('utf-8', 'replace'), 120)}") from None
        if isinstance(content, list):  # content parts
            content = "".join(p.get("text", "") for p in content if isinstance(p, dict))
        if not isinstance(content, str) or not content.strip():
            raise _BadReply("empty answer")
        return content

    def plan(self, instruction: str, *, task=None) -> Plan:
        """Ask the model; retry; fall back or raise ``PlannerError`` (one line) when every attempt failed."""
        if not isinstance(instruction, str) or not instruction.strip():
            raise PlannerError("LLM planner: empty instruction")
        messages = build_messages(instruction)
        attempts = self.retries + 1
        problem = ""
        tried = 0
        for k in range(attempts):
            tried = k + 1
            if k and self.retry_delay_s > 0:
                time.sleep(self.retry_delay_s * k)
            try:
                text = self._post(messages)
            except _Fatal as e:
                problem = str(e)
                break
            except (_Retryable, _BadReply) as e:
                problem = str(e)
                continue
            try:
                return Plan(parse_reply(text), planner=self.name, raw=text)
            except _BadReply as e:
                problem = f"unusable answer: {e}"
                messages = messages + [
                    {"role": "assistant", "content": text},
                    {"role": "user", "content": f"That answer is not valid: {e}. Answer again with JSON only, "
                                                "using only the listed verbs and category names."}]
            except Exception as e:  # noqa: BLE001 - never let a parsing surprise escape as a traceback
                problem = f"unusable answer: {type(e).__name__}: {_one_line(e)}"
        msg = (f"LLM planner ({self.model} at {self.url}): {_one_line(problem)} "
               f"(after {tried} attempt{'s' if tried > 1 else ''})")
        if self.fallback is None:
            raise PlannerError(msg)
        plan = self.fallback.plan(instruction, task=task)
        plan.error = f"{msg}; used the {getattr(self.fallback, 'name', 'fallback')} planner"
        return plan
