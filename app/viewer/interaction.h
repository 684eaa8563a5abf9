// The viewer's mouse and keys over the scene: orbit, pan and dolly; hover (picking the surface under the mouse)
// and its tooltip; the click's meaning (select, place, move, pick the spawn or goal); the box drag that splits a
// surface; Shift+drag sliding the selected model along its plane; and the keyboard shortcuts.
#pragma once

#include "document.h"
#include "ui.h"

namespace arsurf::app {

void handleMouse(Document& doc, Ui& ui);
void handleKeys(Document& doc, Ui& ui);

}  // namespace arsurf::app
