<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the FMI 2.0 modelDescription.xml by fmi3_slave::codegen (cargo build). Do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="PneumaticIPA"
  instantiationToken="{303caebc-0aee-608e-9337-3704687bef81}"
  description="The Intelligent Pneumatic Actuator as a sampled plant: the paper's third-order ARX model with optional dead band, input hysteresis (play), stick-slip friction, transport delay, stroke limits and sensor quantization (a model, not the paper's hardware)"
  generationTool="PneumaticPFC"
  version="0.1.0"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="PneumaticIPA"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    canHandleVariableCommunicationStepSize="true"
    hasEventMode="true"
    providesEvaluateDiscreteStates="false"/>

  <UnitDefinitions>
    <Unit name="mm">
      <BaseUnit m="1" factor="0.001"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <Float64Type name="mm" unit="mm"/>
    <Float64Type name="s" unit="s"/>
    <EnumerationType name="Preset">
      <Item name="custom" value="1" description="The effect parameters as set (all zero: the linear ARX model)"/>
      <Item name="realistic" value="2" description="The realistic preset"/>
    </EnumerationType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: refused calls and values (on unless switched off by name)"/>
    <Category name="logStatusFatal" description="Fatal errors (on unless switched off by name)"/>
    <Category name="logCalls" description="Every FMI function call"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>

  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="u" valueReference="1" causality="input" variability="continuous" start="0"
      description="Valve command u(k), latched at each sample instant"/>
    <Float64 name="position" valueReference="2" causality="output" variability="discrete" initial="exact" declaredType="mm" start="0"
      description="Measured position y(k), mm: quantized, held between samples; y(k) depends on inputs up to u(k-1)"/>
    <Float64 name="true_position" valueReference="3" causality="output" variability="discrete" initial="exact" declaredType="mm" start="0"
      description="True (unquantized) position, mm"/>
    <Enumeration name="preset" valueReference="4" causality="parameter" variability="fixed" initial="exact" declaredType="Preset" start="1"
      description="Effects: 1 = custom (the effect parameters below; all zero is the linear ARX model), 2 = realistic (dead band 10, Coulomb friction 4, static friction 6, delay 1 sample, stroke 200 mm, quantization 0.01 mm)"/>
    <Float64 name="dead_band" valueReference="5" causality="parameter" variability="fixed" initial="exact" start="0"
      description="Dead band on u, units of u (0 = off)"/>
    <Float64 name="coulomb_friction" valueReference="6" causality="parameter" variability="fixed" initial="exact" start="0"
      description="Coulomb (sliding) friction, units of u (0 = off)"/>
    <Float64 name="static_friction" valueReference="7" causality="parameter" variability="fixed" initial="exact" start="0"
      description="Static (breakaway) friction, units of u (0 = off)"/>
    <Int32 name="delay_samples" valueReference="8" causality="parameter" variability="fixed" initial="exact" start="0"
      description="Transport delay of u, samples, 0..64 (0 = off)"/>
    <Float64 name="stroke" valueReference="9" causality="parameter" variability="fixed" initial="exact" declaredType="mm" start="0"
      description="Stroke length: the position is limited to 0..stroke mm (0 = unlimited)"/>
    <Float64 name="quantization" valueReference="10" causality="parameter" variability="fixed" initial="exact" declaredType="mm" start="0"
      description="Sensor resolution, mm (0 = exact)"/>
    <Float64 name="sample_period" valueReference="11" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0.01"
      description="Plant sample period Ts"/>
    <Float64 name="a" valueReference="12" causality="parameter" variability="fixed" initial="exact" start="-1.932 1.092 -0.1577 0 0 0 0 0"
      description="ARX denominator coefficient ai (paper's model by default)">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="b" valueReference="20" causality="parameter" variability="fixed" initial="exact" start="0.001269 0.0004517 -0.0003498 0 0 0 0 0"
      description="ARX numerator coefficient bi, multiplies u(k-i) (paper's model by default)">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="hysteresis" valueReference="28" causality="parameter" variability="fixed" initial="exact" start="0"
      description="Input hysteresis: half-width of the play (backlash) on u, units of u; the valve follows u only once u has moved more than this away from it (0 = off)"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
  </ModelStructure>

</fmiModelDescription>
