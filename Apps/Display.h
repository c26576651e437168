// SPDX-License-Identifier: BSD-3-Clause
// An X display for off-screen rendering: Debian's VTK renders through X only.
#ifndef meshseg_apps_Display_h
#define meshseg_apps_Display_h

#include <string>

namespace meshsegapp
{
/**
 * Makes sure the render windows of this process can open an X display: the
 * one DISPLAY names when it opens; otherwise a virtual display (Xvfb, when it
 * is on the PATH) started here, DISPLAY set to it, stopped when the process
 * ends. False, with `error` a one-line message saying what is missing, when
 * neither works (rendering would abort the process). Decided once per process.
 */
bool EnsureDisplay(std::string& error);
}

#endif
