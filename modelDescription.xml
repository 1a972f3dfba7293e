<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PneumaticPFC"
  guid="{2b8ec82f-09c8-02d2-712c-04448a0e3173}"
  description="Predictive Functional Control with full- or reduced-order state observer for the position of an Intelligent Pneumatic Actuator (ARX model of order 1 to 8)"
  generationTool="PneumaticPFC"
  version="0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="PneumaticPFC"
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
    <SimpleType name="ObserverKind">
      <Enumeration>
        <Item name="full_order" value="1" description="Full-order prediction observer (paper eq. 18)"/>
        <Item name="reduced_order" value="2" description="Reduced-order observer of the unmeasured states"/>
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
    <ScalarVariable name="setpoint" valueReference="1" causality="input" variability="continuous"
      description="Position setpoint r">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="position" valueReference="2" causality="input" variability="continuous"
      description="Measured position y">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="u" valueReference="3" causality="output" variability="discrete" initial="exact"
      description="Valve command u(k), the ARX model's input, clipped to [u_min, u_max]; held between samples">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="position_estimate" valueReference="4" causality="output" variability="discrete" initial="exact"
      description="Position estimate y^ = C x^ used by the last update (the measurement itself for the reduced-order observer)">
      <Real unit="mm" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="x_hat[1]" valueReference="5" causality="output" variability="discrete" initial="exact"
      description="State estimate x^1 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x_hat[2]" valueReference="6" causality="output" variability="discrete" initial="exact"
      description="State estimate x^2 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="x_hat[3]" valueReference="7" causality="output" variability="discrete" initial="exact"
      description="State estimate x^3 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="x_hat[4]" valueReference="8" causality="output" variability="discrete" initial="exact"
      description="State estimate x^4 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="x_hat[5]" valueReference="9" causality="output" variability="discrete" initial="exact"
      description="State estimate x^5 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="x_hat[6]" valueReference="10" causality="output" variability="discrete" initial="exact"
      description="State estimate x^6 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="x_hat[7]" valueReference="11" causality="output" variability="discrete" initial="exact"
      description="State estimate x^7 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="x_hat[8]" valueReference="12" causality="output" variability="discrete" initial="exact"
      description="State estimate x^8 of the observable canonical model (0 past the model order)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="alpha" valueReference="13" causality="parameter" variability="tunable" initial="exact"
      description="Reference-trajectory pole, 0 &lt; alpha &lt;= 1 (1 holds the actuator at rest)">
      <Real min="0" max="1" start="0.9"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="coincidence_horizon" valueReference="14" causality="parameter" variability="fixed" initial="exact"
      description="Coincidence horizon n1 in samples, 0 (automatic) or 1 &lt;= n1 &lt;= 1000; 0 = Rossiter's search with the no-ringing rule">
      <Integer min="0" max="1000" start="8"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="coincidence_horizon_used" valueReference="15" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The coincidence horizon n1 in force">
      <Integer/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="observer" valueReference="16" causality="parameter" variability="fixed" initial="exact"
      description="State observer: 1 (full order) or 2 (reduced order)">
      <Enumeration min="1" max="2" declaredType="ObserverKind" start="2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="observer_pole" valueReference="17" causality="parameter" variability="fixed" initial="exact"
      description="Every observer pole, 0 &lt;= observer_pole &lt; 1 (0 = deadbeat)">
      <Real min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="u_min" valueReference="18" causality="parameter" variability="tunable" initial="exact"
      description="Lower input limit, finite u_min &lt; u_max (inferred default, see documentation)">
      <Real start="-315"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="u_max" valueReference="19" causality="parameter" variability="tunable" initial="exact"
      description="Upper input limit, finite u_min &lt; u_max (inferred default, see documentation)">
      <Real start="315"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="sample_period" valueReference="20" causality="parameter" variability="fixed" initial="exact"
      description="Controller sample period Ts, sample_period &gt; 0 s">
      <Real min="0" unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="a[1]" valueReference="21" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a1 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="-1.932"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="a[2]" valueReference="22" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a2 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="1.092"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="a[3]" valueReference="23" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a3 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="-0.1577"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="a[4]" valueReference="24" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a4 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="a[5]" valueReference="25" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a5 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="a[6]" valueReference="26" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a6 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="a[7]" valueReference="27" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a7 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="a[8]" valueReference="28" causality="parameter" variability="fixed" initial="exact"
      description="ARX denominator coefficient a8 of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="b[1]" valueReference="29" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b1, multiplies u(k-1), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0.001269"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="b[2]" valueReference="30" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b2, multiplies u(k-2), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0.0004517"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="b[3]" valueReference="31" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b3, multiplies u(k-3), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="-0.0003498"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="b[4]" valueReference="32" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b4, multiplies u(k-4), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="b[5]" valueReference="33" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b5, multiplies u(k-5), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="b[6]" valueReference="34" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b6, multiplies u(k-6), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="b[7]" valueReference="35" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b7, multiplies u(k-7), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="b[8]" valueReference="36" causality="parameter" variability="fixed" initial="exact"
      description="ARX numerator coefficient b8, multiplies u(k-8), a finite number (0 for an unused coefficient); paper's model by default">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="offset_free" valueReference="37" causality="parameter" variability="fixed" initial="exact"
      description="Offset-free control, false or true: estimate a constant input disturbance (dead band, friction, gain error) with the observer and compensate it; false reproduces the paper">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="disturbance_estimate" valueReference="38" causality="output" variability="discrete" initial="exact"
      description="Input-disturbance estimate d^ in units of u (0 unless offset_free)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="hold_band" valueReference="39" causality="parameter" variability="fixed" initial="exact"
      description="Hold band of offset-free control, 0 &lt;= hold_band &lt;= 1000 mm (0 = off): near the setpoint a piston held by static friction is kept there with u frozen, or moved onto it by input pulses; set it to the encoder's resolution">
      <Real min="0" max="1000" unit="mm" start="0"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="38" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
