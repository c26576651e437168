// SPDX-License-Identifier: BSD-3-Clause
#include "pqMeshSegTestAbortClicker.h"

#include "pqApplicationCore.h"
#include "pqProgressManager.h"

#include <QApplication>
#include <QFile>
#include <QMouseEvent>
#include <QTextStream>
#include <QToolButton>
#include <QWidget>
#include <QWindow>

//------------------------------------------------------------------------------
pqMeshSegTestAbortClicker::pqMeshSegTestAbortClicker(QObject* parent)
  : Superclass(parent)
{
}

//------------------------------------------------------------------------------
pqMeshSegTestAbortClicker::~pqMeshSegTestAbortClicker() = default;

//------------------------------------------------------------------------------
void pqMeshSegTestAbortClicker::startup()
{
  bool ok = false;
  const int at = qEnvironmentVariableIntValue("MESHSEG_TEST_CLICK_AT", &ok);
  this->ClickAt = ok ? at : -1;
  this->Text = qEnvironmentVariable("MESHSEG_TEST_CLICK_TEXT", "MeshSeg");
  this->LogFile = qEnvironmentVariable("MESHSEG_TEST_CLICK_LOG");
  this->Clock.start();
  pqProgressManager* progress = pqApplicationCore::instance()->getProgressManager();
  QObject::connect(
    progress, &pqProgressManager::progress, this, &pqMeshSegTestAbortClicker::onProgress);
  QObject::connect(
    progress, &pqProgressManager::enableAbort, this, &pqMeshSegTestAbortClicker::onEnableAbort);
}

//------------------------------------------------------------------------------
void pqMeshSegTestAbortClicker::shutdown()
{
  QObject::disconnect(pqApplicationCore::instance()->getProgressManager(), nullptr, this, nullptr);
}

//------------------------------------------------------------------------------
void pqMeshSegTestAbortClicker::Log(const QString& line) const
{
  if (this->LogFile.isEmpty())
  {
    return;
  }
  QFile file(this->LogFile);
  if (file.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text))
  {
    QTextStream(&file) << line << " t=" << this->Clock.elapsed() << "\n";
  }
}

//------------------------------------------------------------------------------
void pqMeshSegTestAbortClicker::onEnableAbort(bool enabled)
{
  this->Log(QString("enable-abort %1").arg(enabled ? 1 : 0));
}

//------------------------------------------------------------------------------
void pqMeshSegTestAbortClicker::onProgress(const QString& message, int percent)
{
  if (this->ClickAt < 0 || percent < this->ClickAt || !message.startsWith(this->Text))
  {
    return;
  }
  this->ClickAt = -1; // once
  QToolButton* button = nullptr;
  for (QWidget* top : QApplication::topLevelWidgets())
  {
    for (QToolButton* b : top->findChildren<QToolButton*>("AbortButton"))
    {
      if (b->isVisible())
      {
        button = b;
      }
    }
  }
  QWindow* window = button ? button->window()->windowHandle() : nullptr;
  if (!window)
  {
    this->Log("no-button");
    return;
  }
  this->Log(QString("click %1 %2 enabled=%3")
              .arg(message)
              .arg(percent)
              .arg(button->isEnabled() ? 1 : 0));
  const QPoint local = button->rect().center();
  const QPointF inWindow = button->mapTo(button->window(), local);
  const QPointF global = button->mapToGlobal(local);
  QCoreApplication::postEvent(window, new QMouseEvent(QEvent::MouseButtonPress, inWindow, inWindow,
                                        global, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier));
  QCoreApplication::postEvent(window, new QMouseEvent(QEvent::MouseButtonRelease, inWindow,
                                        inWindow, global, Qt::LeftButton, Qt::NoButton, Qt::NoModifier));
}
