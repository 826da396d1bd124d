#!/usr/bin/env python3
"""Soak test of the real window: random input from a fixed seed for a fixed time.

Run inside an X display (tests/ui/view/soak_test.sh starts Xvfb):
    soak.py MOUNTWISE OUT_DIR SECONDS SEED

The app starts on the bundled example. Then, until SECONDS have passed, a random action chosen with
random.Random(SEED): drags from the palette into the workspace, drags of the gizmo's arrows, drags
and wheel turns in the workspace (orbit, pan, zoom), clicks on the tool-bar buttons, the Edit and View
menus opened with the mouse and one of their items clicked, menu shortcuts (undo, redo, delete, view,
tools, animation, Plan), Automatic with pause / resume / stop, Save As,
Open of a saved file, Export STL. The app reports its state through MW_GUI_TRACE.

At the end: automatic mode stopped, a Save As, an Open of that file, a last Save As, Quit.
Asserted: the app never died and exited 0; its log has no AddressSanitizer / UBSan / LeakSanitizer report; what it saved on exit
(--save-on-exit, the document in memory) is the design of the last save; a fresh app opening the
last save holds that design again (saved on its exit and compared). Exit 0 when all hold, else 1.
The same seed gives the same sequence of actions; what they hit depends on frame timing."""
import json
import os
import random
import subprocess
import sys
import time

MW, OUT, SECONDS, SEED = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
TRACE = os.path.join(OUT, "trace.txt")
LOG = os.path.join(OUT, "app.log")
W, H = 1600, 1000
# The inside of the workspace in a 1600 x 1000 window (between the tool panel and the palette).
WS = (450, 150, 1150, 800)
SANITIZER_MARKS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                   "WARNING: ThreadSanitizer", "SUMMARY: UndefinedBehaviorSanitizer")
rng = random.Random(SEED)
T0 = time.time()
counts = {}
app = None


def log(msg):
    print(msg, flush=True)


def fail(msg):
    log("FAIL: " + msg)
    try:
        with open(TRACE) as f:
            log("--- trace\n" + f.read())
    except OSError:
        pass
    try:
        with open(LOG) as f:
            log("--- app log (last 80 lines)\n" + "".join(f.readlines()[-80:]))
    except OSError:
        pass
    if app and app.poll() is None:
        app.kill()
    sys.exit(1)


def trace():
    """The app's last trace as {key: rest} plus the lists of rows, handles and buttons."""
    t = {"row": [], "handle": [], "button": [], "widget": []}
    try:
        with open(TRACE) as f:
            lines = f.read().splitlines()
    except OSError:
        return t
    for line in lines:
        k, _, rest = line.partition(" ")
        if k in ("row", "handle", "button", "widget"):
            t[k].append(rest.split(" "))
        else:
            t[k] = rest
    return t


def alive():
    if app.poll() is not None:
        fail(f"the app exited (code {app.returncode}) during the soak")


def note(msg):
    """A line in OUT/actions.log, with the time and the app's frame."""
    with open(os.path.join(OUT, "actions.log"), "a") as f:
        f.write(f"{time.time() - T0:7.1f} s  frame {trace().get('frame', '?'):>6}  {msg}\n")


def frame():
    return int(trace().get("frame", "0") or 0)


def wait_for(what, cond, frames=30):
    """wait_state, failing the soak when the state does not come."""
    t = wait_state(cond, frames=frames)
    if t is None:
        fail(f"waiting for {what}: {frames} frames drawn without it")
    return t


def xdo(*args):
    subprocess.run(["xdotool", *[str(a) for a in args]], check=False)


def key(chord):
    xdo("key", "--clearmodifiers", chord)
    time.sleep(0.3)


def drag(x0, y0, x1, y1, button=1, steps=8):
    xdo("mousemove", x0, y0)
    time.sleep(0.2)
    xdo("mousedown", button)
    time.sleep(0.25)
    for i in range(1, steps + 1):
        xdo("mousemove", round(x0 + (x1 - x0) * i / steps), round(y0 + (y1 - y0) * i / steps))
        time.sleep(0.08)
    time.sleep(0.2)
    xdo("mouseup", button)
    time.sleep(0.4)


def ws_point():
    return rng.randint(WS[0], WS[2]), rng.randint(WS[1], WS[3])


def idle(t):
    return t.get("auto") == "idle"


def poke():
    """One pixel of pointer motion and back: the app draws a frame, and so writes its trace, only
    for input (or while something runs)."""
    xdo("mousemove_relative", 1, 0)
    time.sleep(0.1)
    xdo("mousemove_relative", "--", -1, 0)


def wait_state(cond, frames=15, seconds=600):
    """Waits for the app's state, not for a time: the trace `t` with cond(t), or None once the app
    has drawn `frames` frames since the call without reaching it (it runs, the state does not come:
    the input was lost or refused), or after `seconds` without it (a frozen app). Pokes the pointer
    every 2 s so that an idle app draws (and traces) its state; on a loaded machine llvmpipe draws
    about one frame a second, so no fixed time is short enough or long enough."""
    f0, t0, last_poke = frame(), time.time(), time.time()
    while True:
        alive()
        t = trace()
        if cond(t):
            return t
        if int(t.get("frame", "0") or 0) - f0 >= frames or time.time() - t0 > seconds:
            return None
        if time.time() - last_poke > 2:
            poke()
            last_poke = time.time()
        time.sleep(0.2)


def text_field_focused(t):
    return (t.get("imgui", "0 0 0").split(" ") + ["0", "0"])[1] == "1"


def type_into_prompt(text):
    """The open path prompt: its name field replaced by `text` (checked in the trace). False when
    the text did not arrive after three tries."""
    # The name field takes the keyboard focus (its text selected) a frame or two after the prompt
    # appears. Ctrl+A selects it again: xdotool releases Ctrl before A, and the app's input queue
    # keeps Ctrl down in A's frame (ui/scene/input_queue.cpp), so Select All is never lost.
    wait_state(lambda t: t.get("prompt") != "1" or text_field_focused(t), frames=10)
    for _ in range(3):
        if trace().get("prompt") != "1":
            return False
        key("ctrl+a")
        xdo("type", "--delay", 30, text)
        # The app's input queue hands ImGui a key or character a frame (so that none is lost):
        # the text takes as many frames as it has characters. Wait for the whole name: the path
        # (promptpath) already matches when the stem is in, the suffix being added.
        if wait_state(lambda t: t.get("promptname") == text or t.get("prompt") != "1", frames=len(text) + 30):
            return trace().get("promptname") == text and trace().get("promptpath") == text
        note(f"prompt: the name reads {trace().get('promptname', '')!r}, typing it again")
    return False


def submit_prompt(text):
    """Types `text` into the open prompt and presses Return until the app has answered: the prompt
    closed ("done"), or it shows an error ("error: ..."; the prompt is left open), or the text would
    not go in ("untyped"). "exists: press Save again to replace it" is answered with Return."""
    if not type_into_prompt(text):
        return "untyped"
    answered = lambda t: t.get("prompt") != "1" or t.get("prompterror", "") != ""
    for attempt in range(4):
        key("Return")
        t = wait_state(answered, frames=60)
        if t is None:  # the app drew 60 frames and did not take the Return: press it again
            note("prompt: Return not taken, pressing it again")
            continue
        if t.get("prompt") != "1":
            return "done"
        err = t.get("prompterror", "")
        if "again to replace it" not in err:
            return "error: " + err
        # Replace: the same Return again; what answers it is the prompt closing or a new error.
        answered = lambda t: t.get("prompt") != "1" or t.get("prompterror", "") not in ("", err)
    return "error: no answer to Return"


def close_prompt():
    if trace().get("prompt") == "1":
        key("Escape")
        if not wait_state(lambda t: t.get("prompt") != "1", frames=60):
            fail("the prompt did not close on Escape")
    settle()


def settle(frames=2):
    """After a dialog closes: a few frames until ImGui no longer wants text input (the frame that
    closes a text field still reports it, and the app ignores shortcuts then, as it should)."""
    f0 = frame()
    wait_state(lambda t: int(t.get("frame", "0") or 0) >= f0 + frames and not text_field_focused(t)
               and t.get("prompt") != "1", frames=frames + 15)


def save_as(path):
    """Save As through the dialog; True when the document is clean afterwards."""
    key("ctrl+shift+s")
    if not wait_state(lambda t: t.get("prompt") == "1", frames=15):
        note("save as: the prompt did not open")
        return False
    answer = submit_prompt(path)
    note(f"save as {os.path.basename(path)}: {answer}")
    if answer != "done":  # refused (nothing to save, a write error) or the text would not go in
        note(f"save as: not saved ({trace().get('status', '')})")
        close_prompt()
        return False
    t = wait_state(lambda t: t.get("dirty") == "0", frames=15)
    settle()
    t = trace()
    note(f"save as: dirty {t.get('dirty')}, status {t.get('status', '')}")
    return t.get("dirty") == "0" and os.path.exists(path)


saved = []  # paths of the designs saved so far

# ---- Actions ------------------------------------------------------------------------------------


def act_palette_drop(t):
    rows = [r for r in t["row"] if len(r) == 3]
    if not rows:
        return
    if int(t.get("components", "0") or 0) >= 10:
        return act_delete(t)
    r = rng.choice(rows)
    x, y = ws_point()
    drag(int(float(r[1])), int(float(r[2])), x, y)


def act_gizmo_drag(t):
    if not t["handle"]:
        return act_click_workspace(t)
    h = rng.choice(t["handle"])
    ox, oy, ex, ey = (float(v) for v in h[1:5])
    px, py = ox + 0.7 * (ex - ox), oy + 0.7 * (ey - oy)
    d = rng.uniform(-80, 80)
    n = max(1e-6, ((ex - ox) ** 2 + (ey - oy) ** 2) ** 0.5)
    drag(round(px), round(py), round(px + d * (ex - ox) / n), round(py + d * (ey - oy) / n))


def act_click_workspace(t):
    x, y = ws_point()
    xdo("mousemove", x, y, "click", 1)
    time.sleep(0.4)


def act_view_drag(t):
    x0, y0 = ws_point()
    drag(x0, y0, x0 + rng.randint(-200, 200), y0 + rng.randint(-150, 150), button=rng.choice([1, 2, 3]))


def act_wheel(t):
    x, y = ws_point()
    xdo("mousemove", x, y, "click", "--repeat", rng.randint(1, 4), rng.choice([4, 5]))
    time.sleep(0.3)


def act_tool_button(t):
    buttons = [b for b in t["button"] if len(b) >= 3]
    if not buttons:
        return
    b = rng.choice(buttons)
    xdo("mousemove", int(float(b[1])), int(float(b[2])), "click", 1)
    time.sleep(0.5)


def act_shortcut(t):
    key(rng.choice(["ctrl+z", "ctrl+z", "ctrl+shift+z", "q", "w", "e", "f", "7", "1", "0", "g", "h", "x",
                    "n", "Escape"]))


def act_menu(t):
    """Opens the Edit or View menu with the mouse and clicks one of its enabled items (File holds
    New / Open / Quit, which the other actions drive; Help only opens windows)."""
    heads = {w[0]: w for w in t["widget"] if len(w) >= 3 and w[0] in ("menu-Edit", "menu-View")}
    if not heads:
        return act_shortcut(t)
    h = heads[rng.choice(sorted(heads))]
    xdo("mousemove", int(float(h[1])), int(float(h[2])), "click", 1)
    menu_items = lambda t: [w for w in t["widget"] if len(w) >= 3 and w[0].startswith("menuitem-")]
    t = wait_state(lambda t: menu_items(t), frames=5, seconds=60)
    items = menu_items(t) if t else []
    if not items:
        key("Escape")
        return
    i = items[rng.randrange(len(items))]
    xdo("mousemove", int(float(i[1])), int(float(i[2])), "click", 1)
    time.sleep(0.5)


def act_delete(t):
    if t.get("selected"):
        key("Delete")
    else:
        act_click_workspace(t)


def act_automatic(t):
    if idle(t):
        key("a")
        return
    # Running or paused: pause / resume, or stop and keep the best.
    if rng.random() < 0.3:
        stop = [b for b in t["button"] if len(b) >= 4 and b[3] == "Stop"]
        if stop:
            xdo("mousemove", int(float(stop[0][1])), int(float(stop[0][2])), "click", 1)
            time.sleep(0.5)
            return
    key("p")


def act_save(t):
    if t.get("prompt") == "1" or t.get("discard") == "1":
        return
    path = os.path.join(OUT, f"soak-{len(saved) % 3}.design.json")
    if save_as(path):
        saved.append(path)


def act_open(t):
    # Only a clean, idle document: Open would otherwise ask about the unsaved changes.
    if not saved or t.get("dirty") != "0" or not idle(t) or t.get("prompt") == "1":
        return act_save(t)
    key("ctrl+o")
    if not wait_state(lambda t: t.get("prompt") == "1", frames=15):
        return
    answer = submit_prompt(rng.choice(saved))
    note(f"open: {answer}")
    close_prompt()


def act_export(t):
    if t.get("prompt") == "1" or t.get("export") == "1":
        return
    key("ctrl+e")
    # Not enabled now (no enclosure, the optimizer running): no prompt after a few frames.
    if not wait_state(lambda t: t.get("prompt") == "1", frames=4, seconds=30):
        return
    answer = submit_prompt(os.path.join(OUT, "export"))
    note(f"export: {answer}")
    close_prompt()  # refused (an invalid design): close it


ACTIONS = [  # (weight, action)
    (8, act_palette_drop), (10, act_gizmo_drag), (8, act_click_workspace), (8, act_view_drag),
    (5, act_wheel), (8, act_tool_button), (12, act_shortcut), (5, act_menu), (3, act_delete), (6, act_automatic),
    (3, act_save), (2, act_open), (2, act_export),
]


def choose():
    total = sum(w for w, _ in ACTIONS)
    x = rng.uniform(0, total)
    for w, a in ACTIONS:
        x -= w
        if x <= 0:
            return a
    return ACTIONS[-1][1]


def sanitizer_report(path):
    try:
        with open(path, errors="replace") as f:
            text = f.read()
    except OSError:
        return None
    for mark in SANITIZER_MARKS:
        if mark in text:
            return mark
    return None


def same_design(a, b, tol=1e-9, ignore=("stats", "device", "name")):
    """Equal JSON, numbers to `tol` (relative). Ignored: the volatile "stats", and the names a save
    derives from the file name when the device has none ("device" in a design, "name")."""
    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in ignore}
        if isinstance(x, list):
            return [strip(v) for v in x]
        return x

    def eq(x, y, where):
        if isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(x, bool):
            if abs(x - y) > tol * max(1.0, abs(x), abs(y)):
                return f"{where}: {x} != {y}"
            return None
        if type(x) != type(y):
            return f"{where}: {type(x).__name__} != {type(y).__name__}"
        if isinstance(x, dict):
            if set(x) != set(y):
                return f"{where}: keys {sorted(set(x) ^ set(y))} differ"
            for k in x:
                r = eq(x[k], y[k], f"{where}.{k}")
                if r:
                    return r
            return None
        if isinstance(x, list):
            if len(x) != len(y):
                return f"{where}: {len(x)} != {len(y)} items"
            for i, (u, v) in enumerate(zip(x, y)):
                r = eq(u, v, f"{where}[{i}]")
                if r:
                    return r
            return None
        return None if x == y else f"{where}: {x!r} != {y!r}"

    return eq(strip(a), strip(b), "$")


def main():
    global app
    os.makedirs(OUT, exist_ok=True)
    env = dict(os.environ, MW_GUI_TRACE=TRACE)
    exit_design = os.path.join(OUT, "exit.design.json")
    with open(LOG, "w") as logf:
        app = subprocess.Popen([MW, "gui", "--size", f"{W}x{H}", "--stall-seconds", "5", "--no-recover",
                                "--save-on-exit", exit_design], stdout=logf, stderr=subprocess.STDOUT, env=env)
    t0 = time.time()
    while "frame" not in trace():  # the first frame: no input reaches a window that is not there yet
        alive()
        if time.time() - t0 > 600:
            fail("no window after 600 s")
        time.sleep(0.5)
    xdo("search", "--sync", "--name", "Mountwise")
    start = time.time()
    steps = 0
    while time.time() - start < SECONDS:
        alive()
        t = trace()
        if t.get("discard") == "1":  # cannot happen by design: New / Open / Quit only when clean
            fail("the unsaved-changes dialog opened")
        if t.get("prompt") == "1":  # a prompt left open by an action: close it
            close_prompt()
            continue
        a = choose()
        counts[a.__name__] = counts.get(a.__name__, 0) + 1
        with open(os.path.join(OUT, "actions.log"), "a") as f:
            f.write(f"{time.time() - T0:7.1f} s  frame {t.get('frame', '?'):>6}  {a.__name__[4:]}\n")
        a(t)
        steps += 1
    log(f"soak: {steps} actions in {time.time() - start:.0f} s, seed {SEED}: " +
        ", ".join(f"{k[4:]} {v}" for k, v in sorted(counts.items())))

    # ---- The end: stop the optimizer, save, quit.
    t = trace()
    if not idle(t):
        stop = wait_for("the Stop button", lambda t: any(len(b) >= 4 and b[3] == "Stop" for b in t["button"]))
        b = [b for b in stop["button"] if len(b) >= 4 and b[3] == "Stop"][0]
        xdo("mousemove", int(float(b[1])), int(float(b[2])), "click", 1)
        wait_for("automatic mode to stop", idle, frames=120)
    wait_for("no pending check", lambda t: t.get("pending") == "0", frames=120)
    final = os.path.join(OUT, "final.design.json")
    # Save, Open what was saved, then the last Save As: a Save As after an Open, whatever the random
    # part did (it used to lose its typed path: Ctrl+A without Ctrl, a reopened dialog's old cursor).
    # One try each: the path always goes in, so a failure here is a bug to look at.
    before = os.path.join(OUT, "before-final.design.json")
    if not save_as(before):
        if trace().get("enclosure") != "1":
            fail("the soak ended without an enclosure to save")
        fail("the Save As before the last Open did not leave a clean document")
    key("ctrl+o")
    wait_for("the Open prompt", lambda t: t.get("prompt") == "1", frames=15)
    answer = submit_prompt(before)
    note(f"open {os.path.basename(before)}: {answer}")
    if answer != "done":
        fail(f"the last Open did not open {before}: {answer}")
    settle()
    if not save_as(final):
        if trace().get("enclosure") != "1":
            fail("the soak ended without an enclosure to save")
        fail("the last Save As did not leave a clean document")
    for _ in range(5):
        if app.poll() is not None:
            break
        key("ctrl+q")
        time.sleep(1.5)
    try:
        code = app.wait(60)
    except subprocess.TimeoutExpired:
        fail("the app did not quit")
    if code != 0:
        fail(f"the app exited with code {code}")
    mark = sanitizer_report(LOG)
    if mark:
        fail(f"sanitizer report in the app log: {mark}")
    log("ok   no crash, exit 0, no sanitizer report")

    # ---- What was saved last is what the app held, and it reopens to the same design.
    final_json = json.load(open(final))
    dev = lambda p: json.load(open(p.replace(".design.json", ".device.json")))
    diff = same_design(json.load(open(exit_design)), final_json) or same_design(dev(exit_design), dev(final))
    if diff:
        fail("the design in memory at exit differs from the last save: " + diff)
    reopened = os.path.join(OUT, "reopened.design.json")
    rlog = os.path.join(OUT, "reopen.log")
    with open(rlog, "w") as f:
        r = subprocess.run([MW, "gui", final, "--size", "1200x800", "--no-recover", "--frames", "3",
                            "--screenshot", os.path.join(OUT, "reopened.png"), "--save-on-exit", reopened],
                           stdout=f, stderr=subprocess.STDOUT, timeout=600)
    if r.returncode != 0 or sanitizer_report(rlog):
        fail(f"reopening the last save failed (exit {r.returncode}); see {rlog}")
    diff = same_design(json.load(open(reopened)), final_json) or same_design(dev(reopened), dev(final))
    if diff:
        fail("the last save reopens to a different design: " + diff)
    n = len(final_json.get("placements", []))
    log(f"ok   the last save ({n} placements) reopens to the same design")
    log("soak passed")


if __name__ == "__main__":
    main()
