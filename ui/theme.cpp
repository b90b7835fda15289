#include "theme.hpp"

#include <QPalette>
#include <QStyleFactory>

namespace glint::ui {

void use_studio_theme(QApplication& app) {
  app.setStyle(QStyleFactory::create("Fusion"));
  QPalette p;
  const QColor window(45, 46, 51), base(32, 33, 37), text(222, 222, 228), accent(232, 150, 40);
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::ToolTipBase, QColor(60, 61, 68));
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::PlaceholderText, QColor(130, 130, 138));
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, QColor(58, 59, 65));
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::BrightText, Qt::white);
  p.setColor(QPalette::Highlight, accent);
  p.setColor(QPalette::HighlightedText, QColor(20, 20, 20));
  p.setColor(QPalette::Link, accent);
  p.setColor(QPalette::Disabled, QPalette::Text, QColor(120, 120, 126));
  p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(120, 120, 126));
  p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(120, 120, 126));
  app.setPalette(p);
}

}  // namespace glint::ui
