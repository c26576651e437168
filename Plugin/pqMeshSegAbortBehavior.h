// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pqMeshSegAbortBehavior.h
 * @brief The abort button of ParaView's status bar for MeshSeg filters (the
 * plugin's GUI part, built only for the Qt client).
 *
 * ParaView 5.11 keeps the abort button of its progress widget disabled (no
 * part of it calls pqProgressManager::setEnableAbort(true)) and does not run
 * the Qt event loop while a filter executes in the builtin session
 * (pqProgressManager::setProgress only emits progress(); the widget only
 * repaints), so a click would not be seen before the filter ends. While a
 * MeshSeg algorithm of the builtin session executes, this behaviour
 *  - enables the abort button (pqProgressManager::setEnableAbort);
 *  - on the algorithm's progress events, at most every 50 ms, lets Qt process
 *    pending events: posted events (queued calls, paints), and the mouse and
 *    key events of the progress widget and its abort button. Every other
 *    user input (the render view, menus, the properties panel, closing the
 *    window) is dropped and timers wait, so that no user action and no timed
 *    render starts a pipeline update in the middle of the execution;
 *  - on pqProgressManager::abort() (the button's signal), calls
 *    SetAbortExecute(1) on the running MeshSeg algorithms. The filters poll it
 *    in their progress callback and end with an empty output.
 * After an abort the source is shown as modified (Apply highlighted): Apply
 * (or Reset) runs it again, and nothing else does: a render or a change of
 * another display does not restart it. Changing one of its properties and
 * updating (paraview.simple) runs it again as usual. Displays that Apply made
 * on the aborted (empty) output get the colouring a first Apply gives
 * (SegmentId, SeedRole) once the filter has run again.
 *
 * A run that ends with the algorithm's AbortExecute flag set counts as
 * aborted whoever set it (the button, or the test hook of
 * vtkMeshSegProgress.h). The VTK of ParaView 5.11 (9.2.20230111) does not
 * clear the flag when an algorithm starts executing again: this behaviour
 * clears it once the aborted run has ended.
 *
 * Sources of a remote server are left alone: their algorithms run in
 * pvserver, where ParaView 5.11 gives no way to interrupt them.
 */
#ifndef pqMeshSegAbortBehavior_h
#define pqMeshSegAbortBehavior_h

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>

#include <memory>

class pqPipelineSource;
class pqServerManagerModelItem;
class vtkObject;

class pqMeshSegAbortBehavior : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  pqMeshSegAbortBehavior(QObject* parent = nullptr);
  ~pqMeshSegAbortBehavior() override;

  //@{
  /**
   * Called by the plugin's auto-start interface when the client loads the
   * plugin and when it quits.
   */
  void startup();
  void shutdown();
  //@}

  /**
   * Holds back the events that must not be delivered while a filter runs
   * (installed on the application only around processEvents()).
   */
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void onSourceAdded(pqPipelineSource* source);
  void onSourceRemoved(pqPipelineSource* source);
  void onAbort();
  void onModifiedStateChanged(pqServerManagerModelItem* item);

private:
  void OnStart(vtkObject* caller, unsigned long event, void* data);
  void OnProgress(vtkObject* caller, unsigned long event, void* data);
  void OnEnd(vtkObject* caller, unsigned long event, void* data);
  void MarkAborted(vtkObject* algorithm);
  void ScheduleMarkModified(pqPipelineSource* source);
  bool IsDeliverable(QObject* watched) const;

  struct Internals;
  std::unique_ptr<Internals> Internal;

  Q_DISABLE_COPY(pqMeshSegAbortBehavior)
};

#endif
