<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MassSpringDamper" guid="{8eb9ce6d-ea9c-ac98-c286-a953a52a5542}" description="Damped mass-spring oscillator that tests the FMI export layer" author="ocean-kite FMU developers" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MassSpringDamper" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages of the model"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="A trace of every FMI function call"/>
    <Category name="logAll" description="Every category above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="F" valueReference="0" description="external force" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="m" valueReference="1" description="mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1.0" min="1e-9"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="k" valueReference="2" description="spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="10.0" min="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="c" valueReference="3" description="damping coefficient" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.5" min="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="x0" valueReference="4" description="initial position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="v0" valueReference="5" description="initial velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="substeps" valueReference="6" description="RK4 sub-steps per communication step" causality="parameter" variability="fixed" initial="exact">
      <Integer start="10" min="1" max="100000"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="damping.enabled" valueReference="7" description="damping on" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="label" valueReference="8" description="text echoed in `tag`" causality="parameter" variability="fixed" initial="exact">
      <String start="spring"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="test.panic_at" valueReference="9" description="test hook: panic in the step that reaches this time (negative = never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-1.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="test.discard_at" valueReference="10" description="test hook: fmi2Discard from the step that reaches this time (negative = never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-1.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="test.nan_at" valueReference="11" description="test hook: make `x` NaN in the step that reaches this time (negative = never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="-1.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="x" valueReference="12" description="position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="v" valueReference="13" description="velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="a" valueReference="14" description="acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="energy" valueReference="15" description="kinetic + spring energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="steps" valueReference="16" description="communication steps taken" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="tag" valueReference="17" description="label#steps" causality="output" variability="discrete" initial="calculated">
      <String/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="omega0" valueReference="18" description="undamped natural angular frequency sqrt(k/m)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies="1"/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
