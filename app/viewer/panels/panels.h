// The viewer's panels, one file each (panels/<name>.cpp), drawn in this order down the side window by
// Viewer::frame. Each shows the document and the viewer's state and acts through the document's methods.
#pragma once

#include "arsurf/render/renderer.h"
#include "document.h"
#include "ui.h"

namespace arsurf::app::panels {

void statusLine(Document& doc, Ui& ui);        // status_line.cpp: progress and Cancel, the input, the message
void livePanel(Document& doc, Ui& ui);         // live_panel.cpp: a stream's rates, the player, recording
void openPanel(Document& doc, Ui& ui);         // open_panel.cpp: a path, live sources, built-in scenes, recent
void detectPanel(Document& doc, Ui& ui);       // detect_panel.cpp: the parameter table's sliders, stage runs
void viewPanel(Document& doc, Ui& ui);         // view_panel.cpp: colouring, layers, point size, camera
void surfacesPanel(Document& doc, Ui& ui);     // surfaces_panel.cpp: counts, edit tools, the surface table
void arPanel(Document& doc, Ui& ui);           // ar_panel.cpp: the model, place, move, remove, size and turn
void navigationPanel(Document& doc, Ui& ui);   // navigation_panel.cpp: spawn, goal, the agent, the map's state
void exportPanel(Document& doc, Ui& ui, render::Renderer& renderer);  // export_panel.cpp: PLY PCD JSON GLB PNG
void helpWindow(Ui& ui);                       // help_window.cpp: the mouse and keys
void fileDialog(Document& doc, Ui& ui, render::Renderer& renderer);   // file_dialog.cpp: Ctrl+O, Ctrl+S
// export_panel.cpp: "Replace the file?", asked when an export would replace one (Ui::confirmReplace).
void replaceQuestion(Document& doc, Ui& ui, render::Renderer& renderer);

// Writes `file` (its extension says the format; .png is the view), replacing one only with `overwrite`; when the
// file is there already, asks (Ui::confirmReplace) instead.
void exportFile(Document& doc, Ui& ui, render::Renderer& renderer, const std::string& file, bool overwrite);

}  // namespace arsurf::app::panels
