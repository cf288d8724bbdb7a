<!-- Server-manager XML of the MPS plugin: the proxies that pvpython scripts and
     the ParaView GUI see (DESIGN.md contract: MPSSimulation, MPSWallPressureProbe; MPSParticleLayers of issue 6).
     The build writes the plugin's copy (model_choice_properties.cxx): the model drop-downs come from the
     solver's catalogue, its categories and their names, so they never go stale when the catalogue grows. -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MPSSimulation" class="vtkMPSSimulation" label="MPS Simulation">
      <Documentation short_help="Runs an MPS case; one particles polydata per output time.">
        Opens a case file (as `mps run` does), reports its output times and advances the solver to the
        time the pipeline asks for. Every property is the `mps run --set` override it stands for;
        0 or (case) keeps the case's value.
      </Documentation>
      <StringVectorProperty name="CaseFile" command="SetCaseFile" number_of_elements="1">
        <FileListDomain name="files"/>
        <Hints><FileChooser extensions="json" file_description="MPS case files"/></Hints>
        <Documentation>The case file (JSON).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PresetNames" command="GetPresetNames" information_only="1">
        <StringArrayHelper/>
      </StringVectorProperty>
      <StringVectorProperty name="Preset" command="SetPreset" number_of_elements="1" default_values="(case)">
        <StringListDomain name="list">
          <RequiredProperties><Property name="PresetNames" function="ArrayList"/></RequiredProperties>
        </StringListDomain>
        <Documentation>A preset of the catalogue (mps list); (case) keeps the case's.</Documentation>
      </StringVectorProperty>
      <!-- @MPS_MODEL_CHOICES@ the build writes a drop-down per catalogue category here (Kernel ... WallPressure) -->
      <DoubleVectorProperty name="L0" command="SetL0" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing l0 [m]; 0 keeps the case's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Dt" command="SetDt" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Time step [s] (with AdaptiveTimeStep, the largest step); 0 keeps the case's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndTime" command="SetEndTime" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>End time [s]; 0 keeps the case's.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AdaptiveTimeStep" command="SetAdaptiveTimeStep" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>time.adaptive: each step's dt from CourantNumber at the fastest particle, within Dt (its
          max_dt; 0 keeps the case's) and the viscous and acoustic bounds, landing on the output times.
          Off keeps the case's time stepping.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CourantNumber" command="SetCourantNumber" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AdaptiveTimeStep" value="1"/></Hints>
        <Documentation>time.adaptive.courant: the Courant number of the adaptive steps, 0 &lt; C &lt;= 1.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Overrides" command="AddOverride" clean_command="ClearOverrides"
                            repeat_command="1" number_of_elements_per_command="1" panel_visibility="advanced">
        <Documentation>Further "dotted.key=value" overrides of the case (mps run --set), applied last.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The case's output times.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <!-- Shown as the particles they are, without the user picking a representation: spheres of
             ParaView's default Gaussian radius, coloured by the output's active scalars (pressure). -->
        <RepresentationType view="RenderView" type="Point Gaussian"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="MPSParticleLayers" class="vtkMPSParticleLayers" label="MPS Particle Layers">
      <Documentation short_help="Wall and dummy particle layers of a closed surface, as mps particles writes them.">
        The lattice points (spacing L0) inside the input surface at depth [0, WallLayers L0) are wall
        particles (type 1), the next DummyLayers L0 dummies (type 2), each with the outward `normal` of the
        nearest face: the particles that `mps particles GEOMETRY --l0 L0 --layers W,D` writes for the same
        surface. An open or self-intersecting surface (unless Repair) gives an error and an empty output.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A closed surface (polygons are triangulated), in case coordinates.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="L0" command="SetL0" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing l0 [m] of the case lattice; must be positive.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="WallLayers" command="SetWallLayers" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>Wall layers (1-8), as mps particles --layers W,D.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DummyLayers" command="SetDummyLayers" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>Dummy layers (0-8) below the wall layers.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Repair" command="SetRepair" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Mend holes and self-intersections with CGAL (with a warning) instead of refusing the surface.</Documentation>
      </IntVectorProperty>
    </SourceProxy>
    <SourceProxy name="MPSWallPressureProbe" class="vtkMPSWallPressureProbe" label="MPS Wall Pressure Probe">
      <Documentation short_help="Wall pressure or water height at named points, as probes.csv gives it.">
        One point per probe. Kind wall_pressure (default): `pressure` (the nearest wall particle) and, with a
        sensor radius, `pressure_sensor` (what a flush sensor face of that radius reads, as probes.csv).
        Kind water_height: `water_height` [m], the free-surface height above the point (a wave gauge; needs
        L0). Use PlotDataOverTime (OnlyReportSelectionStatistics=0) for the history.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>The particles of an MPS Simulation.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Probes" command="AddProbe" clean_command="ClearProbes"
                            repeat_command="1" number_of_elements_per_command="1">
        <Documentation>Probes, one per entry, as "name x y z [nx ny nz]": the point and (needed with a sensor radius) the wall's normal there.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ProbeKindNames" command="GetProbeKindNames" information_only="1">
        <StringArrayHelper/>
      </StringVectorProperty>
      <StringVectorProperty name="Kind" command="SetKind" number_of_elements="1" default_values="wall_pressure">
        <StringListDomain name="list">
          <RequiredProperties><Property name="ProbeKindNames" function="ArrayList"/></RequiredProperties>
        </StringListDomain>
        <Documentation>What the probes read (the core's list of probe kinds): wall_pressure or water_height.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SensorRadius" command="SetSensorRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>wall_pressure: radius [m] of the sensor face; 0: no pressure_sensor array.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="L0" command="SetL0" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>water_height: the case's particle spacing l0 [m] (the gauge's radius and gap); needed.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Up" command="SetUp" number_of_elements="3" default_values="0 0 0">
        <Documentation>water_height: the gauge's vertical (against gravity); 0 0 0: +y in 2D, +z in 3D.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
