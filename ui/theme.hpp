#pragma once
// Studio's look: Qt's Fusion style with a dark palette and a warm accent, as in the 3-D tools
// artists use every day (Blender, Maya, Substance), so the character stays the brightest thing
// on screen.

#include <QApplication>

namespace glint::ui {

void use_studio_theme(QApplication& app);

}  // namespace glint::ui
