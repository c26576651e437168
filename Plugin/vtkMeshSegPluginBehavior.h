// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegPluginBehavior.h
 * @brief What the MeshSeg plugin does when ParaView loads it (besides its
 * proxies): display defaults that XML hints cannot express.
 *
 * `vtkMeshSegPluginInitialize()` is listed in the plugin's INITIALIZERS, so
 * ParaView calls it once per process that loads the plugin. On a client
 * (paraview, pvpython, pvbatch; not on pvserver) it
 *  - adds a settings collection, below the site and user settings, that makes
 *    the colour maps of the arrays `SegmentId` and `SeedRole` categorical
 *    (InterpretValuesAsCategories and a qualitative preset). ParaView reads these
 *    settings whenever it creates the colour map for an array of that name;
 *    a user's own saved default for the array still wins;
 *  - watches representation registration: shows the seeds (output port 1
 *    of Seed Selection and Point Guided Segmentation, made Points by the XML
 *    hint RepresentationType) as points of 12 pixels, unless the point size
 *    was already changed (a loaded state), and annotates the categories of
 *    the colour maps of MeshSeg representations (one legend entry per
 *    segment; the seed roles by name).
 */
#ifndef vtkMeshSegPluginBehavior_h
#define vtkMeshSegPluginBehavior_h

void vtkMeshSegPluginInitialize();

#endif
