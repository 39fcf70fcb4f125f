<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="GroundMotion" instantiationToken="{5195b382-fe64-8780-bf05-f9dc74bfcd99}" description="Plays back a PEER ground-motion record from resources/ as the horizontal displacement of two towers, the right one delayed by span / wave speed, and optionally a second one as their vertical displacement" version="0.1.0" generationTool="maglev_bridge 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="GroundMotion" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusWarning" description="Messages of calls returning fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls returning fmi3Discard"/>
    <Category name="logStatusError" description="Messages of calls returning fmi3Error"/>
    <Category name="logStatusFatal" description="Messages of calls returning fmi3Fatal"/>
    <Category name="logCalls" description="Trace of every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.005"/>
  <ModelVariables>
    <Int32 name="record.number" valueReference="0" description="Record in resources/: 1 = TAP017-E.AT2, 2 = IELC180.AT2, 3 = IELC180.DT2, 4 = RSN6_IMPVALL.I_I-ELC180.AT2, 5 = RSN6_IMPVALL.I_I-ELC-UP.AT2" causality="parameter" variability="fixed" min="1" max="5" start="1"/>
    <Float64 name="record.scale" valueReference="1" description="Scale factor on the record" causality="parameter" variability="fixed" unit="1" min="-100.0" max="100.0" start="1.0"/>
    <Float64 name="record.timeShift" valueReference="2" description="Simulation time at which the record starts" causality="parameter" variability="fixed" unit="s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="bridge.span" valueReference="3" description="Distance between the towers" causality="parameter" variability="fixed" unit="m" min="1.0" max="5000.0" start="80.0"/>
    <Float64 name="ground.waveSpeed" valueReference="4" description="Apparent wave speed: the right tower lags by span / waveSpeed" causality="parameter" variability="fixed" unit="m/s" min="1.0" max="100000.0" start="1000.0"/>
    <Float64 name="record.duration" valueReference="5" description="Length of the record" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="record.peakDisplacement" valueReference="6" description="Largest |displacement| of the scaled record" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="ground.displacementLeft" valueReference="7" description="Horizontal displacement of the left tower" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ground.displacementRight" valueReference="8" description="Horizontal displacement of the right tower (delayed)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ground.separation" valueReference="9" description="Tower separation right - left" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Int32 name="record.verticalNumber" valueReference="10" description="Record in resources/ played as the vertical displacement (numbers as record.number; 5 is a vertical component); 0: none, the vertical outputs are 0" causality="parameter" variability="fixed" min="0" max="5" start="0"/>
    <Float64 name="record.verticalScale" valueReference="11" description="Scale factor on the vertical record" causality="parameter" variability="fixed" unit="1" min="-100.0" max="100.0" start="1.0"/>
    <Float64 name="ground.verticalDisplacementLeft" valueReference="12" description="Vertical displacement of the left tower (upward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ground.verticalDisplacementRight" valueReference="13" description="Vertical displacement of the right tower (upward positive, delayed)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="time" valueReference="14" description="Simulation time (the FMU&apos;s clock)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
  </ModelStructure>
</fmiModelDescription>
