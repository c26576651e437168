<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MeshSegOFFReader"
                 class="vtkMeshSegOFFReader"
                 label="MeshSeg OFF Reader">
      <Documentation short_help="Reads an OFF mesh."
                     long_help="Reads an ASCII Object File Format (OFF) mesh, as used by the Princeton Segmentation Benchmark.">
        Reads an ASCII OFF mesh into polygonal data. Face i of the file is cell i
        of the output, so per-face label files (.seg) line up with cell data.
        Comments, header variants (OFF, COFF, NOFF, STOFF ...) and polygons with
        more than three vertices are accepted; malformed files give an error and
        an empty output. Under MPI the file is read once, by rank 0.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The OFF file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off OFF"
                       file_description="OFF mesh (MeshSeg)" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MeshSegPLYReader"
                 class="vtkMeshSegPLYReader"
                 label="MeshSeg PLY Reader">
      <Documentation short_help="Reads a PLY mesh, checking the file first."
                     long_help="Reads a PLY mesh (ascii or binary, faces or triangle strips) and refuses a damaged file with an error instead of crashing.">
        Reads a PLY file (ascii, binary little or big endian; faces and
        triangle strips) into polygonal data, in file order. Colours become
        the arrays RGB or RGBA, nx ny nz the normals, other vertex and face
        properties arrays of their own names. Element counts are checked
        against the file's size and every vertex index against the vertex
        count before the mesh is made, so a cut or corrupt file gives one
        error naming the element and record and an empty output. Under MPI
        the file is read once, by rank 0.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The PLY file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply PLY"
                       file_description="PLY mesh, checked (MeshSeg)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="meshseg_base">
    <!-- What every MeshSeg filter has (vtkMeshSegMeshAlgorithm): the Input
         Cleaning group, stated once; each filter proxy inherits it through
         base_proxygroup / base_proxyname (inherited properties come first in
         the panel; they are advanced ones, shown with the gear button). -->
    <Proxy name="MeshSegMeshAlgorithm">
    <IntVectorProperty name="MergeDuplicatePoints" label="Merge Duplicate Points"
                       command="SetMergeDuplicatePoints" number_of_elements="1"
                       default_values="1" panel_visibility="advanced">
      <BooleanDomain name="bool" />
      <Documentation>Merge points with exactly the same coordinates before computing, so that faces meeting there are neighbours (triangle soups such as STL files repeat each vertex once per face). Results are given to every input point.</Documentation>
    </IntVectorProperty>
    <IntVectorProperty name="RemoveDegenerateFaces" label="Remove Degenerate Faces"
                       command="SetRemoveDegenerateFaces" number_of_elements="1"
                       default_values="1" panel_visibility="advanced">
      <BooleanDomain name="bool" />
      <Documentation>Leave out faces using a point twice, faces of zero area and repeated faces; they still get the results of a neighbouring face. When off, a face using a point twice is an error.</Documentation>
    </IntVectorProperty>
    <IntVectorProperty name="TriangulatePolygons" label="Triangulate Polygons"
                       command="SetTriangulatePolygons" number_of_elements="1"
                       default_values="1" panel_visibility="advanced">
      <BooleanDomain name="bool" />
      <Documentation>Triangulate polygons and triangle strips before computing; results are given per input cell. When off, they are an error.</Documentation>
    </IntVectorProperty>
    <IntVectorProperty name="OrientFaces" label="Orient Faces"
                       command="SetOrientFaces" number_of_elements="1"
                       default_values="0" panel_visibility="advanced">
      <BooleanDomain name="bool" />
      <Documentation>Write the faces consistently oriented (outward on closed parts), as the computation uses them, instead of as in the input. The order of the cells does not change.</Documentation>
    </IntVectorProperty>
    <PropertyGroup label="Input Cleaning">
      <Property name="MergeDuplicatePoints" />
      <Property name="RemoveDegenerateFaces" />
      <Property name="TriangulatePolygons" />
      <Property name="OrientFaces" />
    </PropertyGroup>
    </Proxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshSegGeodesicDistance"
                 base_proxygroup="meshseg_base" base_proxyname="MeshSegMeshAlgorithm"
                 class="vtkMeshSegGeodesicDistance"
                 label="Geodesic Distance">
      <Documentation short_help="Geodesic distance on a triangle mesh from source vertices."
                     long_help="Computes the geodesic (along the surface) distance from one or several source vertices: exact polyhedral geodesics, the heat method or Dijkstra.">
        Adds the point array GeodesicDistance: for every vertex, the length of the
        shortest path on the surface to the nearest source. Sources are point ids
        and/or the vertices nearest to the points of the optional Source Points
        input (for instance picked points from Extract Selection). Methods: Exact
        (window propagation, the improved Chen-Han algorithm), Heat (the heat
        method on an intrinsic Delaunay triangulation; approximate, fast) and
        Dijkstra (along edges; an upper bound). Polygons are
        triangulated and the input cleaned first (Input Cleaning). Vertices beyond Maximum Distance,
        and in components without a source, get NaN.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surface mesh: triangles, or polygons (triangulated first, see Input Cleaning).</Documentation>
      </InputProperty>
      <InputProperty name="SourcePoints" label="Source Points" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional points (e.g. picked points); the nearest mesh vertex of each becomes a source.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SourcePointIds" label="Source Point Ids"
                         command="AddSourceId" clean_command="RemoveAllSourceIds"
                         repeat_command="1" number_of_elements_per_command="1"
                         use_index="0" number_of_elements="1" default_values="0">
        <Documentation>Point ids of the sources (in addition to Source Points).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Dijkstra" />
        </EnumerationDomain>
        <Documentation>Exact: exact polyhedral geodesics. Heat: heat method (approximate, about 1% error). Dijkstra: shortest paths along edges.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumDistance" label="Maximum Distance"
                            command="SetMaximumDistance" number_of_elements="1"
                            default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Stop at this distance (vertices beyond get NaN); 0 means no limit.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeNearestSource" label="Compute Nearest Source"
                         command="SetComputeNearestSource" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Also output the point array NearestSource: the index of the nearest source (a geodesic Voronoi partition).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="DistanceArrayName" label="Distance Array Name"
                            command="SetDistanceArrayName" number_of_elements="1"
                            default_values="GeodesicDistance" panel_visibility="advanced">
        <Documentation>Name of the output distance array.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Sources">
        <Property name="SourcePointIds" />
      </PropertyGroup>
      <PropertyGroup label="Distance">
        <Property name="Method" />
        <Property name="MaximumDistance" />
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="ComputeNearestSource" />
        <Property name="DistanceArrayName" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh Segmentation" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="MeshSegCurvatures"
                 base_proxygroup="meshseg_base" base_proxyname="MeshSegMeshAlgorithm"
                 class="vtkMeshSegCurvatures"
                 label="Curvatures (Two-Ring)">
      <Documentation short_help="Principal curvatures from a two-ring quadric fit."
                     long_help="Principal curvatures, mean, Gaussian and absolute curvature and the shape index of a triangle mesh, from a quadric fitted to each vertex's two-ring neighbourhood.">
        Fits z = a x^2 + b xy + c y^2 + d x + e y to each vertex's neighbourhood
        (two edge rings by default) in a frame whose z axis is the outward vertex
        normal, and outputs the point arrays MinimumCurvature, MaximumCurvature,
        MeanCurvature, GaussCurvature, AbsoluteCurvature (|kmin| + |kmax|) and
        ShapeIndex (+1 convex cap, -1 concave cup, 0 saddle), and optionally the
        principal directions. A convex bump has positive mean curvature; a sphere
        of radius r has curvature 1/r. Polygons are triangulated and the
        input cleaned first (Input Cleaning).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surface mesh: triangles, or polygons (triangulated first, see Input Cleaning).</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfRings" label="Number Of Rings"
                         command="SetNumberOfRings" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation>Neighbourhood size in edge rings (the paper uses 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FitLinearTerms" label="Fit Linear Terms"
                         command="SetFitLinearTerms" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Also fit the linear terms, correcting for an inexact vertex normal.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputePrincipalDirections" label="Compute Principal Directions"
                         command="SetComputePrincipalDirections" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also output MinimumCurvatureDirection and MaximumCurvatureDirection (unit vectors).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Quadric Fit">
        <Property name="NumberOfRings" />
        <Property name="FitLinearTerms" />
      </PropertyGroup>
      <PropertyGroup label="Output">
        <Property name="ComputePrincipalDirections" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh Segmentation" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="MeshSegFeaturePoints"
                 base_proxygroup="meshseg_base" base_proxyname="MeshSegMeshAlgorithm"
                 class="vtkMeshSegFeaturePoints"
                 label="Feature Points">
      <Documentation short_help="Average geodesic distance and feature-point candidates."
                     long_help="Computes the average geodesic distance A of every vertex and marks as feature points the vertices whose A exceeds that of every neighbour (Jiao et al. 2015, eqs. 1-2).">
        Adds the point arrays AverageGeodesicDistance (A(p): the mean geodesic
        distance from p to the rest of its connected component, area weighted),
        NormalizedAverageGeodesicDistance (A scaled to [0, 1] per component) and
        FeaturePoint (1 where A is a strict local maximum over the one-ring).
        Feature points sit at the tips of protrusions. Sampled mode integrates
        over farthest-point samples weighted by their geodesic Voronoi areas;
        All uses every vertex (exact, quadratic cost). The input must be a
        surface mesh (polygons are triangulated first).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surface mesh: triangles, or polygons (triangulated first, see Input Cleaning).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All" />
          <Entry value="1" text="Sampled" />
        </EnumerationDomain>
        <Documentation>All: every vertex is a source (faithful to the paper, O(n^2)). Sampled: farthest-point samples weighted by their Voronoi areas.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSamples" label="Number Of Samples"
                         command="SetNumberOfSamples" number_of_elements="1" default_values="64">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1" />
        </Hints>
        <Documentation>Number of farthest-point samples in Sampled mode.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProxyFaces" label="Proxy Faces"
                         command="SetProxyFaces" number_of_elements="1" default_values="50000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000000" />
        <Documentation>Large meshes: a mesh of more than twice this many faces has the average geodesic distance computed on a coarse copy of about this many faces and carried back to every point (minutes and gigabytes become seconds at millions of faces). 0: always at full resolution; otherwise at least 8.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeodesicMethod" label="Geodesic Method"
                         command="SetGeodesicMethod" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Dijkstra" />
        </EnumerationDomain>
        <Documentation>Geodesic distance used for A.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>Threads of the geodesic solver: 0 automatic (two on a machine with two cores or more), 1 none. The heat method factorises its systems and solves blocks of sample fields concurrently; the result does not depend on it.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Distance Function">
        <Property name="Mode" />
        <Property name="NumberOfSamples" />
        <Property name="ProxyFaces" />
        <Property name="GeodesicMethod" />
        <Property name="NumberOfThreads" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh Segmentation" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="MeshSegSeedSelection"
                 base_proxygroup="meshseg_base" base_proxyname="MeshSegMeshAlgorithm"
                 class="vtkMeshSegSeedSelection"
                 label="Seed Selection">
      <Documentation short_help="Seed points, one per prominent part."
                     long_help="Selects the seeds of the point-guided segmentation: the basic point, the lucky points by Hausdorff diversity, and the centre when it forms a part of its own (Jiao et al. 2015, section 3); or takes user seeds.">
        Adds the point array SeedId (-1 for non-seeds, 0..k-1 in selection order)
        and field data SeedPointIds and SeedRoles (centre, basic, lucky, user).
        The second output holds the seeds as vertices, for glyphs. Uses the
        AverageGeodesicDistance and FeaturePoint arrays of Feature Points when
        present, and computes them otherwise. Seeds can be given instead: point
        ids, or the nearest vertices of the points on the Seed Points input (for
        instance picked points from Extract Selection); then the automatic
        selection is skipped. Polygons are triangulated first.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A triangle mesh, ideally with the arrays of Feature Points.</Documentation>
      </InputProperty>
      <InputProperty name="SeedPoints" label="Seed Points" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional points (e.g. picked points); their nearest vertices become the seeds.</Documentation>
      </InputProperty>
      <IntVectorProperty name="SeedIds" label="Seed Point Ids"
                         command="AddSeedId" clean_command="RemoveAllSeedIds"
                         repeat_command="1" number_of_elements_per_command="1"
                         use_index="0" number_of_elements="0">
        <Documentation>User seeds by point id (leave empty for the automatic selection).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSeeds" label="Maximum Number Of Seeds"
                         command="SetMaximumNumberOfSeeds" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Upper limit of the number of automatic seeds.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RadiusFactor" label="Radius Factor"
                            command="SetRadiusFactor" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Filter radius R (eq. 6) as a fraction of the size of the connected component (twice the largest distance of its vertices from their centroid), used when Radius is 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
                            default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Filter radius R as an absolute length; 0 means use Radius Factor.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CentreRule" label="Centre Rule" command="SetCentreRule"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add the centre (minimum of A) as a seed when it lies in a part of its own.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSampleSeeds" label="Number Of Sample Seeds"
                         command="SetNumberOfSampleSeeds" number_of_elements="1" default_values="32">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Beyond the paper: farthest-point samples added after the paper's seeds (at most one per 40 faces), so that the segmentation starts from an over-segmentation that its merging reduces. 0: the paper's seeds only.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmallComponentAreaFraction" label="Small Component Area Fraction"
                            command="SetSmallComponentAreaFraction" number_of_elements="1"
                            default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.99" />
        <Documentation>Meshes of several pieces: each piece gets its seeds as if it were alone, except that a piece with less than this fraction of the mesh's area (eyes, buttons, the debris of a scan) gets one seed, so one segment. 0: every piece is segmented.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FeaturePointMode" label="Feature Point Mode"
                         command="SetFeaturePointMode" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All" />
          <Entry value="1" text="Sampled" />
        </EnumerationDomain>
        <Documentation>Used only when the input lacks the Feature Points arrays.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSamples" label="Number Of Samples"
                         command="SetNumberOfSamples" number_of_elements="1" default_values="64"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>Used only when the input lacks the Feature Points arrays.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProxyFaces" label="Proxy Faces"
                         command="SetProxyFaces" number_of_elements="1" default_values="50000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000000" />
        <Documentation>Large meshes: a mesh of more than twice this many faces has the average geodesic distance computed on a coarse copy of about this many faces and carried back to every point (minutes and gigabytes become seconds at millions of faces). 0: always at full resolution; otherwise at least 8.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeodesicMethod" label="Geodesic Method"
                         command="SetGeodesicMethod" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Dijkstra" />
        </EnumerationDomain>
        <Documentation>Used only when the input lacks the Feature Points arrays.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Seeds" index="1" />
      <PropertyGroup label="Seeds">
        <Property name="SeedIds" />
        <Property name="MaximumNumberOfSeeds" />
        <Property name="RadiusFactor" />
        <Property name="Radius" />
        <Property name="CentreRule" />
        <Property name="NumberOfSampleSeeds" />
        <Property name="SmallComponentAreaFraction" />
      </PropertyGroup>
      <PropertyGroup label="Distance Function">
        <Property name="FeaturePointMode" />
        <Property name="NumberOfSamples" />
        <Property name="ProxyFaces" />
        <Property name="GeodesicMethod" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh Segmentation" />
        <!-- The seeds as points (the plugin makes them 12 pixels large). -->
        <RepresentationType view="RenderView" type="Points" port="1" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="MeshSegSegmentation"
                 base_proxygroup="meshseg_base" base_proxyname="MeshSegMeshAlgorithm"
                 class="vtkMeshSegSegmentation"
                 label="Seed Guided Segmentation">
      <Documentation short_help="Segments a mesh from its seeds."
                     long_help="Every vertex joins the seed of least path cost (arc length, angular distance and a curvature correction; Jiao et al. 2015 eqs. 10-14), then segments are made connected and merged, least concave boundary first, into a hierarchy cut automatically or at Number Of Segments.">
        Needs the SeedId point array of Seed Selection (and uses the curvature
        arrays of Curvatures (Two-Ring) when present). Adds point and cell arrays
        SegmentId (the cell array is coloured), SegmentCost, the field
        NumberOfSegments and the merge hierarchy (FineSegmentId,
        SegmentMerges, SegmentMergeScores). Polygons are triangulated internally and keep their
        own label. The defaults are the setting measured best on the Princeton
        benchmark; the paper's literal reading is available through the
        advanced properties.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surface mesh with the SeedId array of Seed Selection.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfSegments" label="Number Of Segments"
                         command="SetNumberOfSegments" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>0: automatic. K: exactly K segments (one per connected component at least), cut from the merge hierarchy kept in the output (the slider goes to 100; the filter takes up to 10000).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PathMode" label="Path Mode" command="SetPathMode"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Shortest Path Then Cost (paper)" />
          <Entry value="1" text="Cost As Edge Weight" />
        </EnumerationDomain>
        <Documentation>Paper: the shortest path by edge length, then D measured along it. Cost As Edge Weight: the path of least D.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LengthTerm" label="Length Term" command="SetLengthTerm"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Printed (eq. 11)" />
          <Entry value="1" text="Scaled Edge Length" />
        </EnumerationDomain>
        <Documentation>Printed: (1 + |lp - lq|) ||np - nq|| as in eq. 11. Scaled Edge Length: the edge length over sqrt(area), stretched by (1 + ||np - nq||).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConvexityTest" label="Convexity Test" command="SetConvexityTest"
                         number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean Curvature" />
          <Entry value="1" text="Shape Index" />
          <Entry value="2" text="Dihedral Angle" />
        </EnumerationDomain>
        <Documentation>What makes an edge convex for the choice of the weights.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConvexLengthWeight" label="Convex Length Weight" command="SetConvexLengthWeight"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w1 on convex edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConvexAngleWeight" label="Convex Angle Weight" command="SetConvexAngleWeight"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w2 on convex edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConcaveLengthWeight" label="Concave Length Weight" command="SetConcaveLengthWeight"
                            number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w1 on other (concave) edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConcaveAngleWeight" label="Concave Angle Weight" command="SetConcaveAngleWeight"
                            number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w2 on other (concave) edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureWeight" label="Curvature Weight" command="SetCurvatureWeight"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w3, the weight of the curvature correction (paper: 0.01).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSegmentAreaFraction" label="Minimum Segment Area Fraction" command="SetMinimumSegmentAreaFraction"
                            number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>Segments below this fraction of their component's area are merged into a neighbour (0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeConcavityThreshold" label="Merge Concavity Threshold" command="SetMergeConcavityThreshold"
                            number_of_elements="1" default_values="0.08" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="3.2" />
        <Documentation>Beyond the paper: the automatic count merges neighbouring segments whose shared boundary is less concave than this (radians; 0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeNeckRatio" label="Merge Neck Ratio" command="SetMergeNeckRatio"
                            number_of_elements="1" default_values="1.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Beyond the paper: a boundary shorter than this times sqrt(area of the smaller segment) merges last, so that arms and legs stay parts (0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeBendRadius" label="Merge Bend Radius" command="SetMergeBendRadius"
                            number_of_elements="1" default_values="0.03" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>Beyond the paper: how far from a boundary its bend is measured for that merge, as a fraction of sqrt(component area), so that a crease bends alike on a coarse and a fine mesh (0: the faces around each boundary edge).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeConvexWeight" label="Merge Convex Weight" command="SetMergeConvexWeight"
                            number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Beyond the paper: how much of a boundary's convex bend offsets its concave bend in that merge's score, so that a cut concave on one side and convex on the other (across a curved handle, a bump) merges; it cancels concavity and no more (0: the concave bend alone).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeHollowConvexity" label="Merge Hollow Convexity" command="SetMergeHollowConvexity"
                            number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Beyond the paper: at the automatic cut, a segment whose net convex bend (convex minus concave, over its inner edges) is less than this times sqrt(its area) is hollow, no part (a cup's floor, a pocket's bottom), and joins its least concave neighbour first (0: off).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryRefinementRings" label="Boundary Refinement Rings" command="SetBoundaryRefinementRings"
                         number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Beyond the paper: each boundary between two segments moves to the shortest cut along concave creases within this many face rings of it (0: off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConcaveCreaseFactor" label="Concave Crease Factor" command="SetConcaveCreaseFactor"
                            number_of_elements="1" default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Beyond the paper: extra cost factor of concave creases (0: off).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Distance Function">
        <Property name="PathMode" />
        <Property name="LengthTerm" />
        <Property name="ConvexityTest" />
        <Property name="ConvexLengthWeight" />
        <Property name="ConvexAngleWeight" />
        <Property name="ConcaveLengthWeight" />
        <Property name="ConcaveAngleWeight" />
        <Property name="CurvatureWeight" />
      </PropertyGroup>
      <PropertyGroup label="Clustering">
        <Property name="NumberOfSegments" />
        <Property name="MinimumSegmentAreaFraction" />
        <Property name="MergeConcavityThreshold" />
        <Property name="MergeNeckRatio" />
        <Property name="MergeBendRadius" />
        <Property name="MergeConvexWeight" />
        <Property name="MergeHollowConvexity" />
        <Property name="BoundaryRefinementRings" />
        <Property name="ConcaveCreaseFactor" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh Segmentation" />
      </Hints>
    </SourceProxy>

    <!-- The one-shot filter declares the step filters' properties again
         (with the same names, ranges and defaults: the test
         MeshSegParaView-ProxyDefaults checks them against the C++ defaults).
         ParaView 5.11 proxies have a single base (base_proxygroup), and its
         properties come first in the panel: sharing, say, the segmentation
         weights with MeshSegSegmentation through a base would put them above
         this filter's seeds. -->
    <SourceProxy name="MeshSegPointGuidedSegmentation"
                 base_proxygroup="meshseg_base" base_proxyname="MeshSegMeshAlgorithm"
                 class="vtkMeshSegPointGuidedSegmentation"
                 label="Point Guided Segmentation">
      <Documentation short_help="Segments a mesh into meaningful parts."
                     long_help="The whole point-guided segmentation of Jiao, Zhang and Wu (2015): curvatures, feature points, seeds and the seed-guided segmentation in one filter.">
        Cuts a surface into its parts (legs, body, handle ...). Adds point and
        cell arrays SegmentId (the cell array is coloured), SeedId, the arrays of
        the steps, and the fields NumberOfSegments and StageSeconds. The second
        output holds the seeds as points. Seeds are chosen automatically, or
        given by point ids or by the points on the Seed Points input (for
        instance picked points from Extract Selection). Polygons are
        triangulated internally and keep their own label.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A surface mesh (triangles or polygons).</Documentation>
      </InputProperty>
      <InputProperty name="SeedPoints" label="Seed Points" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>Optional points (e.g. picked points); their nearest vertices become the seeds.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfSegments" label="Number Of Segments"
                         command="SetNumberOfSegments" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>0: automatic. K: exactly K segments (one per connected component at least), cut from the merge hierarchy kept in the output (the slider goes to 100; the filter takes up to 10000). Changing only this re-executes at once: the curvature, geodesics, seeds and assignment of the last run are reused.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateSegmentBlocks" label="Segments As Blocks"
                         command="SetGenerateSegmentBlocks" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Also output each segment as a block of its own (output Segment Blocks: Segment 0, Segment 1, ..., with their cells, arrays and original ids; as Split Segments makes them). Changing only this re-executes at once.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingIterations" label="Smoothing Iterations"
                         command="SetSmoothingIterations" number_of_elements="1" default_values="-1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="10000" />
        <Documentation>Beyond the paper, for noisy meshes (scans): the steps of Taubin smoothing of the geometry every stage measures (the output keeps its points). -1: automatic, only on a mesh that measures as noisy; 0: off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SeedIds" label="Seed Point Ids"
                         command="AddSeedId" clean_command="RemoveAllSeedIds"
                         repeat_command="1" number_of_elements_per_command="1"
                         use_index="0" number_of_elements="0">
        <Documentation>User seeds by point id (leave empty for the automatic selection).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSeeds" label="Maximum Number Of Seeds"
                         command="SetMaximumNumberOfSeeds" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Upper limit of the number of automatic seeds (and so of segments).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RadiusFactor" label="Radius Factor"
                            command="SetRadiusFactor" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Seed filter radius as a fraction of the size of the connected component (twice the largest distance of its vertices from their centroid), used when Radius is 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
                            default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Seed filter radius as an absolute length; 0 means use Radius Factor.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CentreRule" label="Centre Rule" command="SetCentreRule"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add the centre as a seed when it lies in a part of its own.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSampleSeeds" label="Number Of Sample Seeds"
                         command="SetNumberOfSampleSeeds" number_of_elements="1" default_values="32">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Beyond the paper: farthest-point samples added after the paper's seeds (at most one per 40 faces), so that the segmentation starts from an over-segmentation that its merging reduces. 0: the paper's seeds only.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmallComponentAreaFraction" label="Small Component Area Fraction"
                            command="SetSmallComponentAreaFraction" number_of_elements="1"
                            default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.99" />
        <Documentation>Meshes of several pieces: each piece gets its seeds as if it were alone, except that a piece with less than this fraction of the mesh's area (eyes, buttons, the debris of a scan) gets one seed, so one segment. 0: every piece is segmented.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FeaturePointMode" label="Feature Point Mode"
                         command="SetFeaturePointMode" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All" />
          <Entry value="1" text="Sampled" />
        </EnumerationDomain>
        <Documentation>Sources of the average geodesic distance: every vertex, or farthest-point samples.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSamples" label="Number Of Samples"
                         command="SetNumberOfSamples" number_of_elements="1" default_values="64"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>Farthest-point samples of the average geodesic distance.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProxyFaces" label="Proxy Faces"
                         command="SetProxyFaces" number_of_elements="1" default_values="50000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000000" />
        <Documentation>Large meshes: a mesh of more than twice this many faces has the average geodesic distance computed on a coarse copy of about this many faces and carried back to every point (minutes and gigabytes become seconds at millions of faces). 0: always at full resolution; otherwise at least 8.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeodesicMethod" label="Geodesic Method"
                         command="SetGeodesicMethod" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Heat" />
          <Entry value="2" text="Dijkstra" />
        </EnumerationDomain>
        <Documentation>Geodesic distance of the average geodesic distance.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>Threads of every stage that shares out its work: 0 automatic (two on a machine with two cores or more), 1 none. The topology, the curvature fits, the geodesic solver, the edge costs and the segment boundaries' measurements run in parallel; the result does not depend on it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRings" label="Number Of Rings"
                         command="SetNumberOfRings" number_of_elements="1" default_values="2"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation>Curvature neighbourhood in edge rings (the paper uses 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FitLinearTerms" label="Fit Linear Terms"
                         command="SetFitLinearTerms" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Curvature fit with linear terms.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PathMode" label="Path Mode" command="SetPathMode"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Shortest Path Then Cost (paper)" />
          <Entry value="1" text="Cost As Edge Weight" />
        </EnumerationDomain>
        <Documentation>Paper: the shortest path by edge length, then D measured along it. Cost As Edge Weight: the path of least D.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LengthTerm" label="Length Term" command="SetLengthTerm"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Printed (eq. 11)" />
          <Entry value="1" text="Scaled Edge Length" />
        </EnumerationDomain>
        <Documentation>Printed: (1 + |lp - lq|) ||np - nq|| as in eq. 11. Scaled Edge Length: the edge length over sqrt(area), stretched by (1 + ||np - nq||).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConvexityTest" label="Convexity Test" command="SetConvexityTest"
                         number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean Curvature" />
          <Entry value="1" text="Shape Index" />
          <Entry value="2" text="Dihedral Angle" />
        </EnumerationDomain>
        <Documentation>What makes an edge convex for the choice of the weights.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConvexLengthWeight" label="Convex Length Weight" command="SetConvexLengthWeight"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w1 on convex edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConvexAngleWeight" label="Convex Angle Weight" command="SetConvexAngleWeight"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w2 on convex edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConcaveLengthWeight" label="Concave Length Weight" command="SetConcaveLengthWeight"
                            number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w1 on other (concave) edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConcaveAngleWeight" label="Concave Angle Weight" command="SetConcaveAngleWeight"
                            number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w2 on other (concave) edges.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureWeight" label="Curvature Weight" command="SetCurvatureWeight"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>w3, the weight of the curvature correction (paper: 0.01).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSegmentAreaFraction" label="Minimum Segment Area Fraction" command="SetMinimumSegmentAreaFraction"
                            number_of_elements="1" default_values="0.005" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>Segments below this fraction of their component's area are merged into a neighbour (0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeConcavityThreshold" label="Merge Concavity Threshold" command="SetMergeConcavityThreshold"
                            number_of_elements="1" default_values="0.08" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="3.2" />
        <Documentation>Beyond the paper: the automatic count merges neighbouring segments whose shared boundary is less concave than this (radians; 0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeNeckRatio" label="Merge Neck Ratio" command="SetMergeNeckRatio"
                            number_of_elements="1" default_values="1.8" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Beyond the paper: a boundary shorter than this times sqrt(area of the smaller segment) merges last, so that arms and legs stay parts (0: off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeBendRadius" label="Merge Bend Radius" command="SetMergeBendRadius"
                            number_of_elements="1" default_values="0.03" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5" />
        <Documentation>Beyond the paper: how far from a boundary its bend is measured for that merge, as a fraction of sqrt(component area), so that a crease bends alike on a coarse and a fine mesh (0: the faces around each boundary edge).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeConvexWeight" label="Merge Convex Weight" command="SetMergeConvexWeight"
                            number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Beyond the paper: how much of a boundary's convex bend offsets its concave bend in that merge's score, so that a cut concave on one side and convex on the other (across a curved handle, a bump) merges; it cancels concavity and no more (0: the concave bend alone).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeHollowConvexity" label="Merge Hollow Convexity" command="SetMergeHollowConvexity"
                            number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Beyond the paper: at the automatic cut, a segment whose net convex bend (convex minus concave, over its inner edges) is less than this times sqrt(its area) is hollow, no part (a cup's floor, a pocket's bottom), and joins its least concave neighbour first (0: off).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BoundaryRefinementRings" label="Boundary Refinement Rings" command="SetBoundaryRefinementRings"
                         number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Beyond the paper: each boundary between two segments moves to the shortest cut along concave creases within this many face rings of it (0: off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConcaveCreaseFactor" label="Concave Crease Factor" command="SetConcaveCreaseFactor"
                            number_of_elements="1" default_values="0.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Beyond the paper: extra cost factor of concave creases (0: off).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Segments" index="0" />
      <OutputPort name="Seeds" index="1" />
      <OutputPort name="Segment Blocks" index="2" />
      <PropertyGroup label="Segments">
        <Property name="NumberOfSegments" />
        <Property name="GenerateSegmentBlocks" />
        <Property name="SmoothingIterations" />
      </PropertyGroup>
      <PropertyGroup label="Seeds">
        <Property name="SeedIds" />
        <Property name="MaximumNumberOfSeeds" />
        <Property name="RadiusFactor" />
        <Property name="Radius" />
        <Property name="CentreRule" />
        <Property name="NumberOfSampleSeeds" />
        <Property name="SmallComponentAreaFraction" />
      </PropertyGroup>
      <PropertyGroup label="Feature Points and Curvature">
        <Property name="FeaturePointMode" />
        <Property name="NumberOfSamples" />
        <Property name="ProxyFaces" />
        <Property name="GeodesicMethod" />
        <Property name="NumberOfThreads" />
        <Property name="NumberOfRings" />
        <Property name="FitLinearTerms" />
      </PropertyGroup>
      <PropertyGroup label="Distance Function">
        <Property name="PathMode" />
        <Property name="LengthTerm" />
        <Property name="ConvexityTest" />
        <Property name="ConvexLengthWeight" />
        <Property name="ConvexAngleWeight" />
        <Property name="ConcaveLengthWeight" />
        <Property name="ConcaveAngleWeight" />
        <Property name="CurvatureWeight" />
      </PropertyGroup>
      <PropertyGroup label="Clustering">
        <Property name="MinimumSegmentAreaFraction" />
        <Property name="MergeConcavityThreshold" />
        <Property name="MergeNeckRatio" />
        <Property name="MergeBendRadius" />
        <Property name="MergeConvexWeight" />
        <Property name="MergeHollowConvexity" />
        <Property name="BoundaryRefinementRings" />
        <Property name="ConcaveCreaseFactor" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Mesh Segmentation" />
        <!-- The seeds as points (the plugin makes them 12 pixels large). -->
        <RepresentationType view="RenderView" type="Points" port="1" />
      </Hints>
    </SourceProxy>
    <!-- Segments as meshes of their own: one block per SegmentId. -->
    <SourceProxy name="MeshSegSplitSegments"
                 class="vtkMeshSegSplitSegments"
                 label="Split Segments">
      <Documentation short_help="Each segment as a block of its own."
                     long_help="Splits a segmented surface into one block per segment label (Segment 0, Segment 1, ...; No segment for negative labels), each with its cells, their arrays and the original cell and point ids.">
        Takes any surface with a cell array of segment labels (SegmentId by
        default, as the segmentation filters make) and outputs a partitioned
        dataset collection with one block per label, named after it. Each block
        keeps the cells of its label with every point and cell array, and adds
        vtkOriginalCellIds and vtkOriginalPointIds (the ids in the input). Use
        Extract Block to take one segment, or colour by block.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1" />
        <Documentation>A surface with a cell array of segment labels.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SegmentArray" label="Segment Array"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" default_values="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of segment labels (integers; negative: in no segment).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PassOriginalIds" label="Pass Original Ids" command="SetPassOriginalIds"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Add vtkOriginalCellIds and vtkOriginalPointIds to each block.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh Segmentation" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
