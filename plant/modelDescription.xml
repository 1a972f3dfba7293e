<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PneumaticIPA"
  guid="{e7bbf9db-bd52-48d5-684c-19811563ed54}"
  description="The Intelligent Pneumatic Actuator as a sampled plant: the paper's third-order ARX model with optional dead band, input hysteresis (play), stick-slip friction, transport delay, stroke limits and sensor quantization (a model, not the paper's hardware)"
  generationTool="PneumaticPFC"
  version="0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="PneumaticIPA"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="mm">
      <BaseUnit m="1" factor="0.001"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Preset">
      <Enumeration>
        <Item name="custom" value="1" description="The effect parameters as set (all zero: the linear ARX model)"/>
        <Item name="realistic" value="2" description="The realistic preset"/>
      </Enumeration>
    </SimpleType>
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
    <!-- index 1 -->
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"
      description="Valve command u(k), latched at each sample instant">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="position" valueReference="2" causality="output" variability="discrete" initial="exact"
      description="Measured position y(k), mm: quantized, held between samples; y(k) depends on inputs up to u(k-1)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="true_position" valueReference="3" causality="output" variability="discrete" initial="exact"
      description="True (unquantized) position, mm">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="preset" valueReference="4" causality="parameter" variability="fixed" initial="exact"
      description="Effects: 1 = custom (the effect parameters below; all zero is the linear ARX model), 2 = realistic (dead band 10, Coulomb friction 4, static friction 6, delay 1 sample, stroke 200 mm, quantization 0.01 mm)">
      <Enumeration declaredType="Preset" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="dead_band" valueReference="5" causality="parameter" variability="fixed" initial="exact"
      description="Dead band on u, units of u (0 = off)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="coulomb_friction" valueReference="6" causality="parameter" variability="fixed" initial="exact"
      description="Coulomb (sliding) friction, units of u (0 = off)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="static_friction" valueReference="7" causality="parameter" variability="fixed" initial="exact"
      description="Static (breakaway) friction, units of u (0 = off)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="delay_samples" valueReference="8" causality="parameter" variability="fixed" initial="exact"
      description="Transport delay of u, samples, 0..64 (0 = off)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="stroke" valueReference="9" causality="parameter" variability="fixed" initial="exact"
      description="Stroke length: the position is limited to 0..stroke mm (0 = unlimited)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="quantization" valueReference="10" causality="parameter" variability="fixed" initial="exact"
      description="Sensor resolution, mm (0 = exact)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="sample_period" valueReference="11" causality="parameter" variability="fixed" initial="exact"
      description="Plant sample period Ts">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="a[1]" valueReference="12" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a1 (paper's model by default)">
      <Real start="-1.932"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="a[2]" valueReference="13" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a2 (paper's model by default)">
      <Real start="1.092"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="a[3]" valueReference="14" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a3 (paper's model by default)">
      <Real start="-0.1577"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="a[4]" valueReference="15" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a4 (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="a[5]" valueReference="16" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a5 (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="a[6]" valueReference="17" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a6 (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="a[7]" valueReference="18" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a7 (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="a[8]" valueReference="19" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a8 (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="b[1]" valueReference="20" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b1, multiplies u(k-1) (paper's model by default)">
      <Real start="0.001269"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="b[2]" valueReference="21" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b2, multiplies u(k-2) (paper's model by default)">
      <Real start="0.0004517"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="b[3]" valueReference="22" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b3, multiplies u(k-3) (paper's model by default)">
      <Real start="-0.0003498"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="b[4]" valueReference="23" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b4, multiplies u(k-4) (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="b[5]" valueReference="24" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b5, multiplies u(k-5) (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="b[6]" valueReference="25" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b6, multiplies u(k-6) (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="b[7]" valueReference="26" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b7, multiplies u(k-7) (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="b[8]" valueReference="27" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b8, multiplies u(k-8) (paper's model by default)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="hysteresis" valueReference="28" causality="parameter" variability="fixed" initial="exact"
      description="Input hysteresis: half-width of the play (backlash) on u, units of u; the valve follows u only once u has moved more than this away from it (0 = off)">
      <Real start="0"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
    </Outputs>
  </ModelStructure>

</fmiModelDescription>
