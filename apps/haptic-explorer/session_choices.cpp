// SPDX-License-Identifier: MIT
#include "session_choices.h"

#include <QComboBox>
#include <QLabel>
#include <QSettings>
#include <QToolBar>

namespace hx::gui {

namespace {

// A combo box after its title, set to the item of the remembered value, remembering each choice.
QComboBox* addChoice(QToolBar* tools, const QString& title, const char* name, const QString& key,
                     const std::vector<std::pair<QString, QVariant>>& items, const QVariant& default_value) {
  tools->addWidget(new QLabel(" " + title + " "));
  auto* box = new QComboBox;
  box->setObjectName(name);
  for (const auto& [text, value] : items) box->addItem(text, value);
  // Compared as text: a settings file reads every value back as text.
  const QString remembered = QSettings().value(key, default_value).toString();
  for (int i = 0; i < box->count(); ++i) {
    if (box->itemData(i).toString() == remembered) box->setCurrentIndex(i);
  }
  QObject::connect(box, qOverload<int>(&QComboBox::activated), box,
                   [box, key] { QSettings().setValue(key, box->currentData()); });
  tools->addWidget(box);
  return box;
}

}  // namespace

SessionChoices::SessionChoices(QToolBar* tools, QAction* inspect) : QObject(tools) {
  method_ = addChoice(tools, tr("Method"), "method", "session/method",
                      {{tr("best"), methodName(Method::kBest)}, {tr("paper"), methodName(Method::kPaper)}},
                      methodName(Method::kBest));
  method_->setToolTip(
      tr("paper: the paper's tracker and fusion; best: ours. Switching restarts the scenario, "
         "or replays the session with the other method."));
  speed_ = addChoice(tools, tr("Speed"), "speed", "session/speed",
                     {{tr("1x"), 1.0}, {tr("4x"), 4.0}, {tr("as fast as possible"), 0.0}}, 1.0);
  tools->addSeparator();
  tools->addAction(inspect);
  colouring_ =
      addChoice(tools, tr("Colour"), "colouring", "view/colouring",
                {{tr("by distance to the plane"), static_cast<int>(explore::Colouring::kBySignedDistance)},
                 {tr("by finger"), static_cast<int>(explore::Colouring::kByFinger)}},
                static_cast<int>(explore::Colouring::kBySignedDistance));
  connect(method_, qOverload<int>(&QComboBox::activated), this, [this] { emit methodChosen(method()); });
  connect(speed_, qOverload<int>(&QComboBox::activated), this, [this] { emit speedChosen(speed()); });
  connect(colouring_, qOverload<int>(&QComboBox::activated), this,
          [this] { emit colouringChosen(colouring()); });
}

Method SessionChoices::method() const {
  return methodFromName(method_->currentData().toString().toStdString());
}

void SessionChoices::showMethod(Method method) {
  method_->setCurrentIndex(std::max(0, method_->findData(QString(methodName(method)))));
}

double SessionChoices::speed() const { return speed_->currentData().toDouble(); }

explore::Colouring SessionChoices::colouring() const {
  return static_cast<explore::Colouring>(colouring_->currentData().toInt());
}

}  // namespace hx::gui
