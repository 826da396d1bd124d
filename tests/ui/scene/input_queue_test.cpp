// Input from the event callbacks, one frame's worth at a time (issue 16, items 1 and 2).
#include "tests/ui/ui_fixtures.h"

#include "ui/scene/input_queue.h"

#include <map>

using namespace mw::ui;

namespace {

constexpr int kBackspace = 259, kA = 'A', kB = 'B';

// What a per-frame reader (ImGui's KeysDown, our pointer) sees: the key state after each frame's
// events, and how many frames saw the key go down.
struct FrameReader {
  std::map<int, bool> down;
  std::map<int, int> pressedFrames;
  int frames = 0;
  void frame(const std::vector<InputEvent>& events) {
    std::map<int, bool> before = down;
    for (const InputEvent& e : events)
      if ((e.kind == InputKind::Key || e.kind == InputKind::MouseButton) && e.action != kInputRepeat)
        down[(e.kind == InputKind::Key ? 0 : 1000) + e.code] = e.action == kInputPress;
    for (const auto& [k, d] : down)
      if (d && !before[k]) ++pressedFrames[k];
    ++frames;
  }
};

} // namespace

TEST_CASE("12 BackSpace presses shorter than a frame are 12 presses, not 5") {
  // The steps: 12 presses held 120 ms, 50 ms apart, while a frame takes 300 ms. Every
  // 300 ms the frame loop takes what arrived; polling the key state there saw only some presses.
  struct Timed {
    double t;
    InputEvent e;
  };
  std::vector<Timed> timeline;
  for (int i = 0; i < 12; ++i) {
    timeline.push_back({0.17 * i, InputEvent::key(kBackspace, kInputPress)});
    timeline.push_back({0.17 * i + 0.12, InputEvent::key(kBackspace, kInputRelease)});
  }
  InputQueue q;
  FrameReader reader;
  size_t next = 0;
  for (double now = 0.3; next < timeline.size() || !q.empty(); now += 0.3) {
    while (next < timeline.size() && timeline[next].t <= now) q.push(timeline[next++].e);
    reader.frame(q.takeFrame());
    REQUIRE(reader.frames < 200);
  }
  CHECK(reader.pressedFrames[kBackspace] == 12);
  CHECK_FALSE(reader.down[kBackspace]);

  // Polling once a frame (the old way): the key state at each frame's start.
  int polled = 0;
  bool was = false;
  for (double now = 0.3; now < 2.5; now += 0.3) {
    bool isDown = false;
    for (const Timed& t : timeline)
      if (t.t <= now) isDown = t.e.action == kInputPress;
    if (isDown && !was) ++polled;
    was = isDown;
  }
  CHECK(polled < 12); // what the issue saw: presses lost
}

TEST_CASE("a press and its release never share a frame; other keys do") {
  InputQueue q;
  q.push(InputEvent::key(kA, kInputPress));
  q.push(InputEvent::character('a'));
  q.push(InputEvent::key(kB, kInputPress));
  q.push(InputEvent::key(kA, kInputRelease));
  q.push(InputEvent::key(kB, kInputRelease));
  auto f1 = q.takeFrame();
  REQUIRE(f1.size() == 3); // A down, 'a', B down
  CHECK(f1[1].kind == InputKind::Char);
  auto f2 = q.takeFrame();
  REQUIRE(f2.size() == 2); // both releases
  CHECK(q.empty());
  CHECK(keyPresses(f1).size() == 2);
  CHECK(keyPresses(f2).empty());
}

TEST_CASE("text typed right after a click waits for the frame after the click") {
  // Issue 16, item 1: click the parts filter, type "bat". The click must reach the field before
  // the A does, or the A is read while no field is active and starts Automatic.
  InputQueue q;
  q.push(InputEvent::cursor(1450, 90));
  q.push(InputEvent::button(0, kInputPress));
  q.push(InputEvent::button(0, kInputRelease));
  q.push(InputEvent::key(kB, kInputPress));
  q.push(InputEvent::character('b'));
  q.push(InputEvent::key(kB, kInputRelease));
  q.push(InputEvent::key(kA, kInputPress));
  q.push(InputEvent::character('a'));
  auto f1 = q.takeFrame();
  REQUIRE(f1.size() == 2); // the move, the press (it lands where the pointer was)
  CHECK(f1[1].kind == InputKind::MouseButton);
  auto f2 = q.takeFrame();
  REQUIRE(f2.size() == 1); // the release alone: keys wait for the frame after the click
  CHECK(f2[0].action == kInputRelease);
  auto f3 = q.takeFrame();
  REQUIRE(f3.size() == 2); // B down, 'b'; B up would change B twice
  CHECK(keyPresses(f3).front().first == kB);
  auto f4 = q.takeFrame();
  REQUIRE(f4.size() == 3); // B up, A down, 'a'
  CHECK(q.empty());
}

TEST_CASE("a move after a button press goes to the next frame; repeats and focus never split") {
  InputQueue q;
  q.push(InputEvent::button(0, kInputPress));
  q.push(InputEvent::cursor(10, 10));
  q.push(InputEvent::cursor(20, 20));
  q.push(InputEvent::key(kA, kInputRepeat));
  auto f1 = q.takeFrame();
  CHECK(f1.size() == 1);
  auto f2 = q.takeFrame();
  CHECK(f2.size() == 3); // both moves and the repeat
  q.push(InputEvent::cursor(30, 30));
  q.push(InputEvent::scroll(0, 1));
  CHECK(q.takeFrame().size() == 1); // the wheel turns where the pointer arrived
  CHECK(q.takeFrame().size() == 1);
  q.push(InputEvent{InputKind::Focus, 0, 0, 0, 0, 0});
  q.push(InputEvent{InputKind::CursorEnter, 1, 0, 0, 0, 0});
  CHECK(q.takeFrame().size() == 2);
}

TEST_CASE("a chord keeps its modifier when the modifier is released first") {
  // xdotool's `key ctrl+a` (and a quick hand) releases Ctrl before A. Frame by frame, the reader
  // sees the key state after each frame's events: A must go down in a frame that ends with Ctrl
  // still down, or the text field reads a plain A (Select All lost, the soak's typed path appended).
  constexpr int kCtrl = 341, kShift = 340;
  InputQueue q;
  q.push(InputEvent::key(kCtrl, kInputPress));
  q.push(InputEvent::key(kA, kInputPress, 2));
  q.push(InputEvent::key(kCtrl, kInputRelease, 2));
  q.push(InputEvent::key(kA, kInputRelease));
  FrameReader reader;
  auto f1 = q.takeFrame();
  reader.frame(f1);
  REQUIRE(f1.size() == 2); // Ctrl down, A down
  CHECK(reader.down[kCtrl]);
  CHECK(reader.down[kA]);
  auto f2 = q.takeFrame();
  REQUIRE(f2.size() == 2); // Ctrl up, A up
  CHECK(q.empty());

  // A modifier pressed after a key in the same frame is not the key's either (A, then Shift).
  q.push(InputEvent::key(kA, kInputPress));
  q.push(InputEvent::key(kShift, kInputPress));
  CHECK(q.takeFrame().size() == 1);
  CHECK(q.takeFrame().size() == 1);
  // Modifiers first, then the key: one frame (Ctrl+Shift+S).
  q.push(InputEvent::key(kA, kInputRelease));
  q.push(InputEvent::key(kShift, kInputRelease));
  q.takeFrame();
  q.takeFrame();
  q.push(InputEvent::key(kCtrl, kInputPress));
  q.push(InputEvent::key(kShift, kInputPress, 2));
  q.push(InputEvent::key('S', kInputPress, 3));
  CHECK(q.takeFrame().size() == 3);
}
