// Every keyboard and mouse shortcut of the editor, in one list: the in-app
// list (F1) draws it, docs/editor.md repeats it (a test checks that every
// entry is there).
#pragma once

namespace sketchmimic::ui {

struct Shortcut {
  const char* keys;
  const char* action;
};

inline constexpr Shortcut kShortcuts[] = {
    {"Drag on the robot", "draw a stroke: the pressed point follows it, at your speed"},
    {"Drag an obstacle (Ctrl+drag)", "move it in the drawing plane (along its normal); one undo step"},
    {"Drag elsewhere, right drag", "orbit the view"},
    {"Shift+drag, middle drag", "pan the view"},
    {"Mouse wheel", "zoom"},
    {"F, Home", "fit the view to the robot, the strokes and the motion"},
    {"1, 3, 7 (or the numpad's)", "view from the front (along +y), the right side (along -x), the top"},
    {"9 (or numpad 9)", "view along the drawing plane's normal (XY, XZ or YZ)"},
    {"5 (or numpad 5)", "orthographic or perspective projection"},
    {"Space", "play / pause the result"},
    {"Left, Right", "a frame (at the timeline's frame rate) back or on, paused (held: repeats)"},
    {"I, O", "the loop range's in or out point at the playhead"},
    {"Alt+I, Alt+O", "clear the loop range"},
    {"Press or drag on the timeline", "scrub the robot's clock, or the sketch's (the robot goes where the sketch is then)"},
    {"Shift+drag on the robot's timeline", "set the loop range"},
    {"Ctrl+Z", "undo (once per press: holding it does not repeat)"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"E", "edit the active stroke: drag it to move it (timing kept), re-time it in its graph (sidebar)"},
    {"P", "pin the active point's stroke where the robot is at the playhead, at that time (on the beat with a grid)"},
    {"M", "add a marker at the playhead (named in the Playback panel)"},
    {"Mouse wheel, right drag on the timeline", "zoom the timeline about the pointer, pan it"},
    {"Delete", "delete the active point and its stroke (Ctrl+Z brings it back)"},
    {"Escape", "cancel the running solve"},
    {"Double-click or Ctrl+click a document slider (alpha, beta, gamma, a point's weight, limit scale, margin)",
     "type an exact value (Enter commits, Escape keeps the old one)"},
    {"F1", "show or hide this list"},
    {"F3", "show or hide the frame time and the solve's latency (top right of the viewport)"},
    {"F4", "show or hide the message log (every message since the editor started)"},
};

}  // namespace sketchmimic::ui
