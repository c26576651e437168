// SPDX-License-Identifier: BSD-3-Clause
#include "Display.h"

#include <X11/Xlib.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace meshsegapp
{
namespace
{
pid_t VirtualDisplay = -1;

bool CanOpen(const char* name)
{
  if (!name || !*name)
  {
    return false;
  }
  Display* display = XOpenDisplay(name);
  if (!display)
  {
    return false;
  }
  XCloseDisplay(display);
  return true;
}

std::string FindOnPath(const std::string& program)
{
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
  {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
  }
  return std::string();
}

void StopVirtualDisplay()
{
  if (VirtualDisplay > 0)
  {
    kill(VirtualDisplay, SIGTERM);
    waitpid(VirtualDisplay, nullptr, 0);
    VirtualDisplay = -1;
  }
}

/// Starts Xvfb on a free display number (it picks one and writes it to a
/// pipe: -displayfd); the display's name (":N"), or "" with `error`.
std::string StartXvfb(const std::string& xvfb, std::string& error)
{
  int fds[2];
  if (pipe(fds) != 0)
  {
    error = std::string("cannot start Xvfb: ") + std::strerror(errno);
    return std::string();
  }
  const std::string fd = std::to_string(fds[1]);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0)
  {
    // The child: only async-signal-safe calls until exec. Xvfb stops with
    // this process, even when it is killed.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent)
    {
      _exit(127);
    }
    close(fds[0]);
    const int null = open("/dev/null", O_RDWR);
    if (null >= 0)
    {
      dup2(null, STDIN_FILENO);
      dup2(null, STDOUT_FILENO);
      dup2(null, STDERR_FILENO);
    }
    execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
      "-noreset", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  if (pid < 0)
  {
    close(fds[0]);
    error = std::string("cannot start Xvfb: ") + std::strerror(errno);
    return std::string();
  }
  VirtualDisplay = pid;
  std::atexit(StopVirtualDisplay);
  // Xvfb writes "N\n" once it accepts connections.
  std::string number;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline && number.find('\n') == std::string::npos)
  {
    pollfd p{ fds[0], POLLIN, 0 };
    if (poll(&p, 1, 200) > 0)
    {
      char buf[16];
      const ssize_t n = read(fds[0], buf, sizeof(buf));
      if (n <= 0)
      {
        break; // Xvfb exited
      }
      number.append(buf, static_cast<std::size_t>(n));
    }
  }
  close(fds[0]);
  if (number.find('\n') == std::string::npos)
  {
    StopVirtualDisplay();
    error = "cannot render: no X display, and the virtual display " + xvfb + " did not start";
    return std::string();
  }
  return ":" + number.substr(0, number.find('\n'));
}
}

bool EnsureDisplay(std::string& error)
{
  static int state = 0; // 0: not decided, 1: a display, -1: none
  static std::string reason;
  if (state == 0)
  {
    const char* current = std::getenv("DISPLAY");
    if (CanOpen(current))
    {
      state = 1;
    }
    else
    {
      const std::string which = current && *current ? "DISPLAY " + std::string(current) + " cannot be opened"
                                                   : "DISPLAY is not set";
      const std::string xvfb = FindOnPath("Xvfb");
      if (xvfb.empty())
      {
        reason = "cannot render: no X display (" + which +
          ") and no Xvfb to start one (Debian: apt-get install xvfb)";
        state = -1;
      }
      else
      {
        const std::string name = StartXvfb(xvfb, reason);
        if (!name.empty() && setenv("DISPLAY", name.c_str(), 1) == 0 && CanOpen(name.c_str()))
        {
          state = 1;
        }
        else
        {
          if (reason.empty())
          {
            reason = "cannot render: the virtual display " + name + " started by " + xvfb + " cannot be opened";
          }
          StopVirtualDisplay();
          state = -1;
        }
      }
    }
  }
  if (state < 0)
  {
    error = reason;
  }
  return state > 0;
}
}
