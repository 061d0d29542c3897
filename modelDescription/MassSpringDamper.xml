<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of MassSpringDamper by its modelDescription generator; do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="MassSpringDamper" guid="{5f3646e3-9eda-87ac-74d9-8beedfa0f4b1}" description="A mass on a spring and a damper in one dimension: I dv/dt = F - R v - x/C, dx/dt = v. Integrated exactly (matrix exponential, force held over a step)." author="lwr-cosim" version="1.0.0" generationTool="lwr-cosim fmi2 glue" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="MassSpringDamper" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state changes of the instance (initialization, termination, reset)"/>
    <Category name="logStatusWarning" description="messages of calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="messages of calls returning fmi2Discard"/>
    <Category name="logStatusError" description="messages of calls returning fmi2Error (always sent)"/>
    <Category name="logStatusFatal" description="messages of calls returning fmi2Fatal (always sent)"/>
    <Category name="logAll" description="every category"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="F" valueReference="1" description="force applied to the mass, along x (held over a step)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="x" valueReference="2" description="position of the mass along x, 0 where the spring is relaxed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="v" valueReference="3" description="velocity of the mass along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="I" valueReference="4" description="mass (bond-graph inertia), &gt; 0" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="C" valueReference="5" description="spring compliance (1 / stiffness); 0 removes the spring" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/N" min="0" start="1"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="R" valueReference="6" description="viscous damping (bond-graph resistance)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="x0" valueReference="7" description="position at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="v0" valueReference="8" description="velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="7"/>
      <Unknown index="3" dependencies="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
