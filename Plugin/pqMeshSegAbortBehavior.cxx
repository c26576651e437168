// SPDX-License-Identifier: BSD-3-Clause
#include "pqMeshSegAbortBehavior.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqProgressManager.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkPVDataInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkWeakPointer.h"

#include <QApplication>
#include <QEvent>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <cstring>
#include <vector>

namespace
{
// Qt processes pending events at most this often while a filter runs: often
// enough for a click to feel immediate, rarely enough to cost nothing.
constexpr qint64 EventInterval = 50; // ms

bool IsMeshSegAlgorithm(vtkSMProxy* proxy)
{
  const char* name = proxy ? proxy->GetXMLName() : nullptr;
  return name && std::strncmp(name, "MeshSeg", 7) == 0;
}

// Events that must not reach anything but the progress widget while a filter
// runs: they could start a render, a pipeline update or the end of the
// application from within the filter's execution.
bool IsHeldBack(QEvent::Type type)
{
  switch (type)
  {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::Shortcut:
    case QEvent::ShortcutOverride:
    case QEvent::ContextMenu:
    case QEvent::TouchBegin:
    case QEvent::TouchUpdate:
    case QEvent::TouchEnd:
    case QEvent::TabletPress:
    case QEvent::TabletMove:
    case QEvent::TabletRelease:
    case QEvent::DragEnter:
    case QEvent::DragMove:
    case QEvent::Drop:
    case QEvent::Close:
      return true;
    default:
      return false;
  }
}
}

namespace
{
// Displays made while the output was that of an aborted run (empty) got no
// colour array: colour them as a first Apply does (segments by SegmentId,
// seeds by SeedRole), unless the user already picked one.
void ColorAsShown(pqPipelineSource* source)
{
  if (!source)
  {
    return;
  }
  const struct
  {
    const char* Name;
    int Association;
  } arrays[] = { { "SegmentId", vtkDataObject::FIELD_ASSOCIATION_CELLS },
    { "SeedRole", vtkDataObject::FIELD_ASSOCIATION_POINTS } };
  for (int port = 0; port < source->getNumberOfOutputPorts(); ++port)
  {
    for (pqDataRepresentation* repr : source->getRepresentations(port, nullptr))
    {
      vtkSMProxy* proxy = repr ? repr->getProxy() : nullptr;
      vtkPVDataInformation* info = repr ? repr->getInputDataInformation() : nullptr;
      if (!proxy || !info || vtkSMPVRepresentationProxy::GetUsingScalarColoring(proxy))
      {
        continue;
      }
      for (const auto& array : arrays)
      {
        if (info->GetArrayInformation(array.Name, array.Association))
        {
          vtkSMPVRepresentationProxy::SetScalarColoring(proxy, array.Name,
            array.Association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? vtkDataObject::CELL
                                                                           : vtkDataObject::POINT);
          proxy->UpdateVTKObjects();
          repr->renderViewEventually();
          break;
        }
      }
    }
  }
}
}

struct pqMeshSegAbortBehavior::Internals
{
  struct Watched
  {
    QPointer<pqPipelineSource> Source;
    vtkWeakPointer<vtkAlgorithm> Algorithm;
    unsigned long Tags[3] = { 0, 0, 0 };
  };
  std::vector<Watched> Sources;
  // MeshSeg algorithms between their StartEvent and EndEvent (an outer one
  // may wait for an inner one only through the pipeline: usually one).
  std::vector<vtkWeakPointer<vtkAlgorithm>> Running;
  // Sources whose last execution was aborted: Apply runs them again.
  std::vector<QPointer<pqPipelineSource>> Aborted;
  // Sources run again after an abort: their displays may need colouring.
  std::vector<QPointer<pqPipelineSource>> Rerun;
  QPointer<pqProgressManager> ProgressManager;
  QElapsedTimer SinceEvents;
  bool Processing = false;

  Watched* Find(vtkObject* algorithm)
  {
    for (Watched& w : this->Sources)
    {
      if (w.Algorithm == algorithm)
      {
        return &w;
      }
    }
    return nullptr;
  }
};

//------------------------------------------------------------------------------
pqMeshSegAbortBehavior::pqMeshSegAbortBehavior(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
}

//------------------------------------------------------------------------------
pqMeshSegAbortBehavior::~pqMeshSegAbortBehavior()
{
  this->shutdown();
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::startup()
{
  pqApplicationCore* core = pqApplicationCore::instance();
  if (!core || this->Internal->ProgressManager)
  {
    return;
  }
  this->Internal->ProgressManager = core->getProgressManager();
  QObject::connect(this->Internal->ProgressManager, &pqProgressManager::abort, this,
    &pqMeshSegAbortBehavior::onAbort);
  pqServerManagerModel* model = core->getServerManagerModel();
  QObject::connect(
    model, &pqServerManagerModel::sourceAdded, this, &pqMeshSegAbortBehavior::onSourceAdded);
  QObject::connect(model, &pqServerManagerModel::preSourceRemoved, this,
    &pqMeshSegAbortBehavior::onSourceRemoved);
  // Sources made before the plugin was loaded (a state, a script).
  for (pqPipelineSource* source : model->findItems<pqPipelineSource*>())
  {
    this->onSourceAdded(source);
  }
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::shutdown()
{
  for (Internals::Watched& w : this->Internal->Sources)
  {
    if (w.Algorithm)
    {
      for (unsigned long tag : w.Tags)
      {
        w.Algorithm->RemoveObserver(tag);
      }
    }
  }
  this->Internal->Sources.clear();
  this->Internal->Running.clear();
  if (pqApplicationCore* core = pqApplicationCore::instance())
  {
    QObject::disconnect(core->getServerManagerModel(), nullptr, this, nullptr);
  }
  if (this->Internal->ProgressManager)
  {
    QObject::disconnect(this->Internal->ProgressManager, nullptr, this, nullptr);
    this->Internal->ProgressManager = nullptr;
  }
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::onSourceAdded(pqPipelineSource* source)
{
  vtkSMProxy* proxy = source ? source->getProxy() : nullptr;
  // Only the builtin session has the algorithm in this process.
  if (!IsMeshSegAlgorithm(proxy) || !source->getServer() || source->getServer()->isRemote())
  {
    return;
  }
  auto* algorithm = vtkAlgorithm::SafeDownCast(proxy->GetClientSideObject());
  if (!algorithm || this->Internal->Find(algorithm))
  {
    return;
  }
  Internals::Watched w;
  w.Source = source;
  w.Algorithm = algorithm;
  w.Tags[0] = algorithm->AddObserver(vtkCommand::StartEvent, this, &pqMeshSegAbortBehavior::OnStart);
  w.Tags[1] =
    algorithm->AddObserver(vtkCommand::ProgressEvent, this, &pqMeshSegAbortBehavior::OnProgress);
  w.Tags[2] = algorithm->AddObserver(vtkCommand::EndEvent, this, &pqMeshSegAbortBehavior::OnEnd);
  this->Internal->Sources.push_back(w);
  QObject::connect(source, &pqProxy::modifiedStateChanged, this,
    &pqMeshSegAbortBehavior::onModifiedStateChanged);
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::onSourceRemoved(pqPipelineSource* source)
{
  auto& sources = this->Internal->Sources;
  for (auto it = sources.begin(); it != sources.end(); ++it)
  {
    if (it->Source == source)
    {
      if (it->Algorithm)
      {
        for (unsigned long tag : it->Tags)
        {
          it->Algorithm->RemoveObserver(tag);
        }
      }
      sources.erase(it);
      break;
    }
  }
  auto& aborted = this->Internal->Aborted;
  aborted.erase(std::remove(aborted.begin(), aborted.end(), source), aborted.end());
  auto& rerun = this->Internal->Rerun;
  rerun.erase(std::remove(rerun.begin(), rerun.end(), source), rerun.end());
  QObject::disconnect(source, nullptr, this, nullptr);
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::OnStart(vtkObject* caller, unsigned long, void*)
{
  auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
  if (!algorithm)
  {
    return;
  }
  this->Internal->Running.emplace_back(algorithm);
  if (this->Internal->Running.size() == 1)
  {
    this->Internal->SinceEvents.start();
    if (this->Internal->ProgressManager)
    {
      this->Internal->ProgressManager->setEnableAbort(true);
    }
  }
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::OnProgress(vtkObject*, unsigned long, void*)
{
  Internals& internal = *this->Internal;
  // Progress of the worker threads, if any, is not the GUI's business; a
  // nested progress event (from a paint) does not process events again.
  if (internal.Processing || internal.Running.empty() || !qApp ||
    QThread::currentThread() != qApp->thread() ||
    internal.SinceEvents.elapsed() < EventInterval)
  {
    return;
  }
  internal.Processing = true;
  // pqProgressManager blocks presses on everything but the progress widget,
  // also on the top-level window that Qt delivers them to first: eventFilter
  // does that job instead while events are processed here.
  const bool blocked = internal.ProgressManager && !internal.ProgressManager->unblockEvents(true);
  qApp->installEventFilter(this);
  // No timers (ParaView renders and plays its tests on timers) and no
  // sockets (a remote connection): paint events, and the clicks on the
  // abort button that eventFilter lets through.
  QCoreApplication::processEvents(QEventLoop::ExcludeSocketNotifiers | QEventLoop::X11ExcludeTimers);
  qApp->removeEventFilter(this);
  if (blocked && internal.ProgressManager)
  {
    internal.ProgressManager->unblockEvents(false);
  }
  internal.Processing = false;
  internal.SinceEvents.start();
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::OnEnd(vtkObject* caller, unsigned long, void*)
{
  Internals& internal = *this->Internal;
  auto it = std::find(internal.Running.begin(), internal.Running.end(), caller);
  if (it == internal.Running.end())
  {
    return;
  }
  internal.Running.erase(it);
  auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
  // Aborted: by the button (onAbort), or by anything else that set the flag
  // during the run (the test hook of vtkMeshSegProgress.h, a script).
  if (algorithm && algorithm->GetAbortExecute())
  {
    this->MarkAborted(algorithm);
    // The VTK of ParaView 5.11 (9.2.20230111) no longer clears the flag when
    // an algorithm starts executing: left set, every later run would stop at
    // once.
    algorithm->SetAbortExecute(0);
  }
  else if (Internals::Watched* w = internal.Find(caller))
  {
    auto rerun = std::find(internal.Rerun.begin(), internal.Rerun.end(), w->Source);
    if (rerun != internal.Rerun.end())
    {
      internal.Rerun.erase(rerun);
      // After the Apply has shown the new output.
      QPointer<pqPipelineSource> source = w->Source;
      QTimer::singleShot(1, this, [source]() { ColorAsShown(source); });
    }
  }
  if (internal.Running.empty() && internal.ProgressManager)
  {
    internal.ProgressManager->setEnableAbort(false);
  }
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::MarkAborted(vtkObject* algorithm)
{
  Internals::Watched* w = this->Internal->Find(algorithm);
  if (w && w->Source)
  {
    this->ScheduleMarkModified(w->Source);
  }
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::ScheduleMarkModified(pqPipelineSource* source)
{
  // Only once the Apply (or update) that ran the filter is over: it marks
  // the source unmodified at its end, which must not count as the next
  // Apply. A timer (not a queued call: those are delivered by the event
  // processing during an execution, timers are not) fires from the main
  // event loop.
  QPointer<pqPipelineSource> pointer = source;
  QTimer::singleShot(1, this, [this, pointer]() {
    if (!pointer)
    {
      return;
    }
    if (!this->Internal->Running.empty())
    {
      this->ScheduleMarkModified(pointer);
      return;
    }
    auto& aborted = this->Internal->Aborted;
    if (std::find(aborted.begin(), aborted.end(), pointer) == aborted.end())
    {
      aborted.push_back(pointer);
    }
    // Apply highlighted: the output is that of an aborted run.
    pointer->setModifiedState(pqProxy::MODIFIED);
  });
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::onModifiedStateChanged(pqServerManagerModelItem* item)
{
  auto* source = qobject_cast<pqPipelineSource*>(item);
  auto& aborted = this->Internal->Aborted;
  auto it = std::find(aborted.begin(), aborted.end(), source);
  if (!source || it == aborted.end() || source->modifiedState() != pqProxy::UNMODIFIED)
  {
    return;
  }
  // Applied (Apply, or Reset): the output of the aborted run is out of date,
  // so that the update that follows runs the filter again even when no
  // property changed. Done only now so that a render or a change of another
  // display in between does not restart it.
  aborted.erase(it);
  this->Internal->Rerun.emplace_back(source);
  vtkSMProxy* proxy = source->getProxy();
  if (auto* algorithm = vtkAlgorithm::SafeDownCast(proxy->GetClientSideObject()))
  {
    algorithm->Modified();
  }
  proxy->MarkDirty(proxy);
}

//------------------------------------------------------------------------------
void pqMeshSegAbortBehavior::onAbort()
{
  // The button is enabled only while a MeshSeg algorithm runs; an abort of
  // something else (another plugin enabling the button) is not ours.
  for (const auto& algorithm : this->Internal->Running)
  {
    if (algorithm)
    {
      algorithm->SetAbortExecute(1);
    }
  }
}

//------------------------------------------------------------------------------
bool pqMeshSegAbortBehavior::IsDeliverable(QObject* watched) const
{
  // Qt hands an input event to the top-level window first, which passes it
  // on to the widget under the mouse or with the focus: filtered there.
  if (watched && watched->isWindowType())
  {
    return true;
  }
  if (!this->Internal->ProgressManager)
  {
    return false;
  }
  // The progress widget and its abort button (pqStatusBar adds both), also
  // when Qt delivers to a child or to the widget's window handle.
  for (const QPointer<QObject>& allowed : this->Internal->ProgressManager->nonBlockableObjects())
  {
    for (QObject* o = watched; o; o = o->parent())
    {
      if (o == allowed)
      {
        return true;
      }
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool pqMeshSegAbortBehavior::eventFilter(QObject* watched, QEvent* event)
{
  if (this->Internal->Processing && IsHeldBack(event->type()) && !this->IsDeliverable(watched))
  {
    // A close event left accepted would close the window all the same.
    event->ignore();
    return true;
  }
  return this->Superclass::eventFilter(watched, event);
}
