// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TestSupport.h
 * @brief The whole test-support library (MeshSegTestSupport), for the tests
 *        and the benchmarks: synthetic meshes, shapes with known parts (and
 *        the parts of the animal and the cup of Data/),
 *        implicit surfaces, the data folders and checks on labellings. Not
 *        part of the product.
 */
#ifndef meshseg_testing_TestSupport_h
#define meshseg_testing_TestSupport_h

#include "meshseg/testing/Data.h"
#include "meshseg/testing/ImplicitSurfaces.h"
#include "meshseg/testing/KnownParts.h"
#include "meshseg/testing/Labels.h"
#include "meshseg/testing/Meshes.h"
#include "meshseg/testing/Shapes.h"

#endif
