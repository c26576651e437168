// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pqMeshSegTestAbortClicker.h
 * @brief Test helper (Testing/ParaView/TestGUIAbort.py): presses the abort
 * button of ParaView's status bar while a MeshSeg filter runs.
 *
 * With MESHSEG_TEST_CLICK_AT=<percent> in the environment, the first time the
 * progress manager reports a progress whose text starts with
 * MESHSEG_TEST_CLICK_TEXT (default "MeshSeg": any MeshSeg algorithm) at or
 * above that percentage, it posts a left-button press and release at the centre of
 * the abort button to the main window, as the window system delivers a
 * click: Qt passes them on to the button only if the button is enabled and
 * only when events are processed during the execution. Without it the plugin
 * only logs (for the tests that abort through the hook of
 * vtkMeshSegProgress.h instead). Every step is written
 * to the file MESHSEG_TEST_CLICK_LOG, one line each, ending with the
 * milliseconds since the plugin started (" t=<ms>"): "enable-abort 0|1" (the
 * button enabled or disabled), "click <message> <percent> enabled=0|1",
 * "no-button".
 */
#ifndef pqMeshSegTestAbortClicker_h
#define pqMeshSegTestAbortClicker_h

#include <QElapsedTimer>
#include <QObject>
#include <QString>

class pqMeshSegTestAbortClicker : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqMeshSegTestAbortClicker(QObject* parent = nullptr);
  ~pqMeshSegTestAbortClicker() override;

  void startup();
  void shutdown();

private Q_SLOTS:
  void onProgress(const QString& message, int percent);
  void onEnableAbort(bool enabled);

private:
  void Log(const QString& line) const;

  int ClickAt = -1;
  QString Text;
  QString LogFile;
  QElapsedTimer Clock;

  Q_DISABLE_COPY(pqMeshSegTestAbortClicker)
};

#endif
