<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="GroundMotion" guid="{c2442cca-f53b-85b8-b4a4-c5afe077b646}" description="Plays back a PEER ground-motion record from resources/ as the horizontal displacement of two towers, the right one delayed by span / wave speed, and optionally a second one as their vertical displacement" version="0.1.0" generationTool="maglev_bridge 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="GroundMotion" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events and informational messages"/>
    <Category name="logStatusWarning" description="Messages of calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls returning fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls returning fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls returning fmi2Fatal"/>
    <Category name="logCalls" description="Trace of every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.005"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="record.number" valueReference="0" description="Record in resources/: 1 = TAP017-E.AT2, 2 = IELC180.AT2, 3 = IELC180.DT2, 4 = RSN6_IMPVALL.I_I-ELC180.AT2, 5 = RSN6_IMPVALL.I_I-ELC-UP.AT2" causality="parameter" variability="fixed">
      <Integer min="1" max="5" start="1"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="record.scale" valueReference="1" description="Scale factor on the record" causality="parameter" variability="fixed">
      <Real unit="1" min="-100.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="record.timeShift" valueReference="2" description="Simulation time at which the record starts" causality="parameter" variability="fixed">
      <Real unit="s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="bridge.span" valueReference="3" description="Distance between the towers" causality="parameter" variability="fixed">
      <Real unit="m" min="1.0" max="5000.0" start="80.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="ground.waveSpeed" valueReference="4" description="Apparent wave speed: the right tower lags by span / waveSpeed" causality="parameter" variability="fixed">
      <Real unit="m/s" min="1.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="record.duration" valueReference="5" description="Length of the record" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="record.peakDisplacement" valueReference="6" description="Largest |displacement| of the scaled record" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="ground.displacementLeft" valueReference="7" description="Horizontal displacement of the left tower" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="ground.displacementRight" valueReference="8" description="Horizontal displacement of the right tower (delayed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="ground.separation" valueReference="9" description="Tower separation right - left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="record.verticalNumber" valueReference="10" description="Record in resources/ played as the vertical displacement (numbers as record.number; 5 is a vertical component); 0: none, the vertical outputs are 0" causality="parameter" variability="fixed">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="record.verticalScale" valueReference="11" description="Scale factor on the vertical record" causality="parameter" variability="fixed">
      <Real unit="1" min="-100.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="ground.verticalDisplacementLeft" valueReference="12" description="Vertical displacement of the left tower (upward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="ground.verticalDisplacementRight" valueReference="13" description="Vertical displacement of the right tower (upward positive, delayed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
