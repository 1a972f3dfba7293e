<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the FMI 2.0 modelDescription.xml by fmi3_slave::codegen (cargo build). Do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="PneumaticPFC"
  instantiationToken="{21033f7f-09da-abd6-3e9f-31043096f969}"
  description="Predictive Functional Control with full- or reduced-order state observer for the position of an Intelligent Pneumatic Actuator (ARX model of order 1 to 8)"
  generationTool="PneumaticPFC"
  version="0.1.0"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="PneumaticPFC"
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
    <EnumerationType name="ObserverKind">
      <Item name="full_order" value="1" description="Full-order prediction observer (paper eq. 18)"/>
      <Item name="reduced_order" value="2" description="Reduced-order observer of the unmeasured states"/>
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
    <Float64 name="setpoint" valueReference="1" causality="input" variability="continuous" declaredType="mm" start="0"
      description="Position setpoint r"/>
    <Float64 name="position" valueReference="2" causality="input" variability="continuous" declaredType="mm" start="0"
      description="Measured position y"/>
    <Float64 name="u" valueReference="3" causality="output" variability="discrete" initial="exact" start="0"
      description="Valve command u(k), the ARX model's input, clipped to [u_min, u_max]; held between samples"/>
    <Float64 name="position_estimate" valueReference="4" causality="output" variability="discrete" initial="exact" declaredType="mm" start="0"
      description="Position estimate y^ = C x^ used by the last update (the measurement itself for the reduced-order observer)"/>
    <Float64 name="x_hat" valueReference="5" causality="output" variability="discrete" initial="exact" start="0 0 0 0 0 0 0 0"
      description="State estimate x^i of the observable canonical model (0 past the model order)">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="alpha" valueReference="13" causality="parameter" variability="tunable" initial="exact" min="0" max="1" start="0.9"
      description="Reference-trajectory pole, 0 &lt; alpha &lt;= 1 (1 holds the actuator at rest)"/>
    <Int32 name="coincidence_horizon" valueReference="14" causality="parameter" variability="fixed" initial="exact" min="0" max="1000" start="8"
      description="Coincidence horizon n1 in samples, 0 (automatic) or 1 &lt;= n1 &lt;= 1000; 0 = Rossiter's search with the no-ringing rule"/>
    <Int32 name="coincidence_horizon_used" valueReference="15" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="The coincidence horizon n1 in force"/>
    <Enumeration name="observer" valueReference="16" causality="parameter" variability="fixed" initial="exact" declaredType="ObserverKind" min="1" max="2" start="2"
      description="State observer: 1 (full order) or 2 (reduced order)"/>
    <Float64 name="observer_pole" valueReference="17" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.5"
      description="Every observer pole, 0 &lt;= observer_pole &lt; 1 (0 = deadbeat)"/>
    <Float64 name="u_min" valueReference="18" causality="parameter" variability="tunable" initial="exact" start="-315"
      description="Lower input limit, finite u_min &lt; u_max (inferred default, see documentation)"/>
    <Float64 name="u_max" valueReference="19" causality="parameter" variability="tunable" initial="exact" start="315"
      description="Upper input limit, finite u_min &lt; u_max (inferred default, see documentation)"/>
    <Float64 name="sample_period" valueReference="20" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" start="0.01"
      description="Controller sample period Ts, sample_period &gt; 0 s"/>
    <Float64 name="a" valueReference="21" causality="parameter" variability="fixed" initial="exact" start="-1.932 1.092 -0.1577 0 0 0 0 0"
      description="ARX denominator coefficient ai of A = 1 + a1 z^-1 + ..., a finite number (0 for an unused coefficient); paper's model by default">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="b" valueReference="29" causality="parameter" variability="fixed" initial="exact" start="0.001269 0.0004517 -0.0003498 0 0 0 0 0"
      description="ARX numerator coefficient bi, multiplies u(k-i), a finite number (0 for an unused coefficient); paper's model by default">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="offset_free" valueReference="37" causality="parameter" variability="fixed" initial="exact" start="false"
      description="Offset-free control, false or true: estimate a constant input disturbance (dead band, friction, gain error) with the observer and compensate it; false reproduces the paper"/>
    <Float64 name="disturbance_estimate" valueReference="38" causality="output" variability="discrete" initial="exact" start="0"
      description="Input-disturbance estimate d^ in units of u (0 unless offset_free)"/>
    <Float64 name="hold_band" valueReference="39" causality="parameter" variability="fixed" initial="exact" declaredType="mm" min="0" max="1000" start="0"
      description="Hold band of offset-free control, 0 &lt;= hold_band &lt;= 1000 mm (0 = off): near the setpoint a piston held by static friction is kept there with u frozen, or moved onto it by input pulses; set it to the encoder's resolution"/>
  </ModelVariables>

  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <InitialUnknown valueReference="15"/>
  </ModelStructure>

</fmiModelDescription>
