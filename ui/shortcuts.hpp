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
    {"Drag elsewhere, right drag", "orbit the view"},
    {"Shift+drag, middle drag", "pan the view"},
    {"Mouse wheel", "zoom"},
    {"F, Home", "fit the view to the robot, the strokes and the motion"},
    {"Space", "play / pause the result"},
    {"Ctrl+Z", "undo (once per press: holding it does not repeat)"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"Delete", "delete the active point and its stroke (Ctrl+Z brings it back)"},
    {"Escape", "cancel the running solve"},
    {"Double-click or Ctrl+click a weight slider", "type an exact value (Enter commits, Escape keeps the old one)"},
    {"F1", "show or hide this list"},
    {"F3", "show or hide the frame time and the solve's latency (top right of the viewport)"},
};

}  // namespace sketchmimic::ui
