// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegErrorObserver
 * @brief   While it lives, catches the ErrorEvents of an object (and, for an
 *          algorithm, of its executive) and keeps the first message, without
 *          VTK's "ERROR: In FILE, line N\nvtkClass (0x...): " prefix.
 *
 * The errors it catches are not printed. Header only, not wrapped: the read
 * path (vtkMeshSegMeshReader) and the meshseg tool report a VTK object's own
 * message once, without the executive's noise.
 */
#ifndef vtkMeshSegErrorObserver_h
#define vtkMeshSegErrorObserver_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkMeshSegErrorObserver
{
public:
  explicit vtkMeshSegErrorObserver(vtkObject* object)
    : Object(object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(&vtkMeshSegErrorObserver::OnError);
    this->ObjectTag = object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
    {
      this->Executive = algorithm->GetExecutive();
      this->ExecutiveTag = this->Executive->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    }
  }
  ~vtkMeshSegErrorObserver()
  {
    this->Object->RemoveObserver(this->ObjectTag);
    if (this->Executive)
    {
      this->Executive->RemoveObserver(this->ExecutiveTag);
    }
  }
  vtkMeshSegErrorObserver(const vtkMeshSegErrorObserver&) = delete;
  vtkMeshSegErrorObserver& operator=(const vtkMeshSegErrorObserver&) = delete;

  /// Whether an error was reported.
  bool HasError() const { return this->Seen; }

  /// The first error's message ("unknown error" for an error without one),
  /// or an empty string.
  const std::string& GetFirstMessage() const { return this->Message; }

private:
  static void OnError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<vtkMeshSegErrorObserver*>(clientData);
    if (self->Seen)
    {
      return;
    }
    self->Seen = true;
    self->Message = callData ? static_cast<const char*>(callData) : "";
    const auto colon = self->Message.find("): ");
    if (colon != std::string::npos)
    {
      self->Message.erase(0, colon + 3);
    }
    while (!self->Message.empty() && (self->Message.back() == '\n' || self->Message.back() == ' '))
    {
      self->Message.pop_back();
    }
    if (self->Message.empty())
    {
      self->Message = "unknown error";
    }
  }

  vtkObject* Object;
  vtkSmartPointer<vtkExecutive> Executive;
  vtkNew<vtkCallbackCommand> Callback;
  unsigned long ObjectTag = 0;
  unsigned long ExecutiveTag = 0;
  bool Seen = false;
  std::string Message;
};

#endif
