/** @file
 * dlls.h: the Dual-Layer Light Source plugin ABI (umbrella header). Compiles as C99 and C++. */
#ifndef DLLS_H
#define DLLS_H

#include "dlls_core.h"
#include "dlls_document.h"
#include "dlls_edit.h"
#include "dlls_entry.h"
#include "dlls_host.h"
#include "dlls_light.h"
#include "dlls_light_set.h"
#include "dlls_platform.h"
#include "dlls_render.h"
#include "dlls_result.h"
#include "dlls_scene.h"
#include "dlls_types.h"
#include "dlls_version.h"

#endif /* DLLS_H */
