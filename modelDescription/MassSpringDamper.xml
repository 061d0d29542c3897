<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of MassSpringDamper by its modelDescription generator; do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="MassSpringDamper" guid="{b5477b93-36d7-f526-3e6e-452bb4b53f41}" description="A mass on a spring and a damper in one dimension: I dv/dt = F - R v - x/C, dx/dt = v. Integrated exactly (matrix exponential, force held over a step); with contact slots connected (a ContactWorld's body[k].contact[m] outputs), the contact law is integrated along the step." author="lwr-cosim" version="1.0.0" generationTool="lwr-cosim fmi2 glue" variableNamingConvention="structured">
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
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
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
    <ScalarVariable name="F" valueReference="1" description="force applied to the mass, along x (held over a step; corrected by the contact slots where they are connected)" causality="input" variability="continuous">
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
    <!-- 9 -->
    <ScalarVariable name="port_f" valueReference="9" description="force that acted on the mass at the end of the last step: F, with the contact slots integrated along the step (F itself before the first step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="contact_law.stiffness" valueReference="11" description="Hunt-Crossley stiffness k [N/m^n] of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real min="0" start="1e+06"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="contact_law.exponent" valueReference="12" description="Hunt-Crossley exponent n of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real min="1" start="1"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="contact_law.damping" valueReference="13" description="Hunt-Crossley damping c [s/m] of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real unit="s/m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="contact_law.friction_coefficient" valueReference="14" description="Coulomb friction coefficient mu of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real min="0" start="0.5"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="contact_law.friction_velocity" valueReference="15" description="sliding speed of the friction regularisation [m/s] of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real unit="m/s" min="1e-09" start="0.001"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="contact[1].depth" valueReference="101" description="overlap (&gt; 0) or minus the gap of contact slot 1 at the communication point" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="contact[1].point[1]" valueReference="102" description="contact point of contact slot 1, fixed to the mass, relative to its centre, axis 1" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="contact[1].point[2]" valueReference="103" description="contact point of contact slot 1, fixed to the mass, relative to its centre, axis 2" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="contact[1].point[3]" valueReference="104" description="contact point of contact slot 1, fixed to the mass, relative to its centre, axis 3" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="contact[1].normal[1]" valueReference="105" description="unit normal of contact slot 1 towards the mass, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="contact[1].normal[2]" valueReference="106" description="unit normal of contact slot 1 towards the mass, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="contact[1].normal[3]" valueReference="107" description="unit normal of contact slot 1 towards the mass, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="contact[1].other_velocity[1]" valueReference="108" description="velocity of the other side's point of contact slot 1, in the world, axis 1" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="contact[1].other_velocity[2]" valueReference="109" description="velocity of the other side's point of contact slot 1, in the world, axis 2" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="contact[1].other_velocity[3]" valueReference="110" description="velocity of the other side's point of contact slot 1, in the world, axis 3" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="contact[2].depth" valueReference="111" description="overlap (&gt; 0) or minus the gap of contact slot 2 at the communication point" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="contact[2].point[1]" valueReference="112" description="contact point of contact slot 2, fixed to the mass, relative to its centre, axis 1" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="contact[2].point[2]" valueReference="113" description="contact point of contact slot 2, fixed to the mass, relative to its centre, axis 2" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="contact[2].point[3]" valueReference="114" description="contact point of contact slot 2, fixed to the mass, relative to its centre, axis 3" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="contact[2].normal[1]" valueReference="115" description="unit normal of contact slot 2 towards the mass, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="contact[2].normal[2]" valueReference="116" description="unit normal of contact slot 2 towards the mass, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="contact[2].normal[3]" valueReference="117" description="unit normal of contact slot 2 towards the mass, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="contact[2].other_velocity[1]" valueReference="118" description="velocity of the other side's point of contact slot 2, in the world, axis 1" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="contact[2].other_velocity[2]" valueReference="119" description="velocity of the other side's point of contact slot 2, in the world, axis 2" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="contact[2].other_velocity[3]" valueReference="120" description="velocity of the other side's point of contact slot 2, in the world, axis 3" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="contact[3].depth" valueReference="121" description="overlap (&gt; 0) or minus the gap of contact slot 3 at the communication point" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="contact[3].point[1]" valueReference="122" description="contact point of contact slot 3, fixed to the mass, relative to its centre, axis 1" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="contact[3].point[2]" valueReference="123" description="contact point of contact slot 3, fixed to the mass, relative to its centre, axis 2" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="contact[3].point[3]" valueReference="124" description="contact point of contact slot 3, fixed to the mass, relative to its centre, axis 3" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="contact[3].normal[1]" valueReference="125" description="unit normal of contact slot 3 towards the mass, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="contact[3].normal[2]" valueReference="126" description="unit normal of contact slot 3 towards the mass, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="contact[3].normal[3]" valueReference="127" description="unit normal of contact slot 3 towards the mass, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="contact[3].other_velocity[1]" valueReference="128" description="velocity of the other side's point of contact slot 3, in the world, axis 1" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="contact[3].other_velocity[2]" valueReference="129" description="velocity of the other side's point of contact slot 3, in the world, axis 2" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="contact[3].other_velocity[3]" valueReference="130" description="velocity of the other side's point of contact slot 3, in the world, axis 3" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="contact[4].depth" valueReference="131" description="overlap (&gt; 0) or minus the gap of contact slot 4 at the communication point" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="contact[4].point[1]" valueReference="132" description="contact point of contact slot 4, fixed to the mass, relative to its centre, axis 1" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="contact[4].point[2]" valueReference="133" description="contact point of contact slot 4, fixed to the mass, relative to its centre, axis 2" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="contact[4].point[3]" valueReference="134" description="contact point of contact slot 4, fixed to the mass, relative to its centre, axis 3" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="contact[4].normal[1]" valueReference="135" description="unit normal of contact slot 4 towards the mass, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="contact[4].normal[2]" valueReference="136" description="unit normal of contact slot 4 towards the mass, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="contact[4].normal[3]" valueReference="137" description="unit normal of contact slot 4 towards the mass, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="contact[4].other_velocity[1]" valueReference="138" description="velocity of the other side's point of contact slot 4, in the world, axis 1" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="contact[4].other_velocity[2]" valueReference="139" description="velocity of the other side's point of contact slot 4, in the world, axis 2" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="contact[4].other_velocity[3]" valueReference="140" description="velocity of the other side's point of contact slot 4, in the world, axis 3" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="7"/>
      <Unknown index="3" dependencies="8"/>
      <Unknown index="9" dependencies="1"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
