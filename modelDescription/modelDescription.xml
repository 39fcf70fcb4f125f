<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MaglevBridge" guid="{19b987fd-1bc2-84aa-912c-de762a73ff79}" description="EDS maglev masses with hybrid LQR+PID control and a constraint rule base crossing a suspension bridge shaken by horizontal and vertical ground motion (Yau&apos;s model, with vertical support motion; see documentation/index.html)" author="maglev-bridge developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="maglev_bridge 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="MaglevBridge" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V.m/(A.s)">
      <BaseUnit kg="1" m="3" s="-4" A="-2"/>
    </Unit>
    <Unit name="V.m/A">
      <BaseUnit kg="1" m="3" s="-3" A="-2"/>
    </Unit>
    <Unit name="V.s.m/A">
      <BaseUnit kg="1" m="3" s="-2" A="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="m2.rad/m">
      <BaseUnit m="1" rad="1"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="4.4" stepSize="0.005"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="bridge.span" valueReference="0" description="Span L between the towers" causality="parameter" variability="fixed">
      <Real unit="m" min="1.0" max="5000.0" start="80.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="bridge.bendingStiffness" valueReference="1" description="Flexural rigidity EI of the girder" causality="parameter" variability="fixed">
      <Real unit="N.m2" min="1000.0" max="100000000000000.0" start="29600000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="bridge.massPerLength" valueReference="2" description="Mass m of beam and cable per length (its weight is the cable&apos;s dead load)" causality="parameter" variability="fixed">
      <Real unit="kg/m" min="1.0" max="1000000.0" start="5000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="bridge.damping" valueReference="3" description="Viscous damping c per length" causality="parameter" variability="fixed">
      <Real unit="N.s/m2" min="0.0" max="100000000.0" start="1880.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="bridge.cableAxialStiffness" valueReference="4" description="Cable axial stiffness Ec Ac" causality="parameter" variability="fixed">
      <Real unit="N" min="1000.0" max="100000000000000.0" start="16000000000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="bridge.cableSag" valueReference="5" description="Cable sag y0 at mid-span (less than the span)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="1000.0" start="8.8"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="bridge.cable" valueReference="6" description="Suspension cable present; false leaves a plain simply supported beam" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="bridge.modes" valueReference="7" description="Number N of Galerkin sine modes" causality="parameter" variability="fixed">
      <Integer min="1" max="1024" start="16"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="train.cars" valueReference="8" description="Number of cars (cars x massesPerCar &lt;= vehicle slots)" causality="parameter" variability="fixed">
      <Integer min="1" max="8" start="4"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="train.massesPerCar" valueReference="9" description="Lumped masses per car: 2 (the paper) or 1" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="train.intraCarSpacing" valueReference="10" description="Spacing d1 of the two masses of a car" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="200.0" start="20.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="train.interCarSpacing" valueReference="11" description="Spacing d2 between the rear mass of a car and the front mass of the next" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="200.0" start="5.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="train.speed" valueReference="12" description="Running speed v" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.01" max="300.0" start="60.55555555555556"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="train.entryTime" valueReference="13" description="Time t_g at which the first mass enters the bridge" causality="parameter" variability="fixed">
      <Real unit="s" min="-10000000.0" max="10000000.0" start="0.5"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="train.movingForces" valueReference="14" description="Replace the maglev masses by constant moving forces M g (verification)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="vehicle.mass" valueReference="15" description="Lumped mass M = Mv + mw" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="vehicle.nominalGap" valueReference="16" description="Nominal levitation gap h0" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="1.0" start="0.15"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="vehicle.nominalCurrent" valueReference="17" description="Nominal control current i0" causality="parameter" variability="fixed">
      <Real unit="A" min="0.001" max="100000.0" start="25.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="vehicle.resistance" valueReference="18" description="Circuit resistance R0" causality="parameter" variability="fixed">
      <Real unit="Ohm" min="1e-6" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="vehicle.inductanceFactor" valueReference="19" description="Factor in Gamma0 = 2 p0 (h0/i0)^2 x factor (1e-3: p0 in kN, docs/INTERPRETATION.md)" causality="parameter" variability="fixed">
      <Real unit="1" min="1e-9" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="control.lqrStateWeight" valueReference="20" description="LQR state weight k_b" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.001" max="1000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="control.lqrControlWeight" valueReference="21" description="LQR control weight R" causality="parameter" variability="fixed">
      <Real unit="m/N" min="1e-12" max="1000.0" start="1e-5"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="control.Kp" valueReference="22" description="PID proportional gain" causality="parameter" variability="fixed">
      <Real unit="V.m/A" min="0.0" max="1000000.0" start="0.72"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="control.Ki" valueReference="23" description="PID integral gain" causality="parameter" variability="fixed">
      <Real unit="V.m/(A.s)" min="0.0" max="1000000.0" start="4.65"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="control.Kd" valueReference="24" description="PID derivative gain" causality="parameter" variability="fixed">
      <Real unit="V.s.m/A" min="0.0" max="1000000.0" start="0.047"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="control.constraints" valueReference="25" description="Constraint rule base (eqs 26-34) active" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="control.maxAcceleration" valueReference="26" description="Acceleration limit a_max of rules 3 and 4" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.001" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="control.gapBand" valueReference="27" description="Half-width dh of the gap band [h0 - dh, h0 + dh] (less than h0)" causality="parameter" variability="fixed">
      <Real unit="m" min="1e-5" max="1.0" start="0.02"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="control.previewHorizon" valueReference="28" description="Preview horizon of the predictive constraint layer (0: the reactive rule base)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="5.0" start="0.4"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="control.maxJerk" valueReference="29" description="Largest rate of change of a mass&apos;s acceleration under the predictive layer (the plan&apos;s safety wins)" causality="parameter" variability="fixed">
      <Real unit="m/s3" min="0.001" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="control.rideFrequency" valueReference="30" description="Natural frequency of the predictive layer&apos;s ride target: rest at the height the band ahead admits with the least excursion (0: the LQR&apos;s comfort target)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.0" max="20.0" start="0.8"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="control.inputNoise" valueReference="31" description="Standard deviation of the noise on each tower-input sample that the predictive layer&apos;s estimator of the towers&apos; motion assumes" causality="parameter" variability="fixed">
      <Real unit="m" min="1e-9" max="1.0" start="0.0001"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="track.irregularity" valueReference="32" description="Guide-rail irregularity from the FRA class-6 PSD applied" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="track.seed" valueReference="33" description="Seed of the irregularity&apos;s random phases" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="track.roughness" valueReference="34" description="PSD coefficient A_v" causality="parameter" variability="fixed">
      <Real unit="m2.rad/m" min="1e-15" max="0.01" start="1.5e-7"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="track.lowCorner" valueReference="35" description="PSD corner omega_r" causality="parameter" variability="fixed">
      <Real unit="rad/m" min="1e-9" max="100.0" start="2.06e-6"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="track.highCorner" valueReference="36" description="PSD corner omega_c" causality="parameter" variability="fixed">
      <Real unit="rad/m" min="1e-9" max="100.0" start="0.825"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="track.minWavelength" valueReference="37" description="Shortest generated wavelength" causality="parameter" variability="fixed">
      <Real unit="m" min="0.2" max="2000.0" start="1.0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="track.maxWavelength" valueReference="38" description="Longest generated wavelength (more than minWavelength)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.2" max="2000.0" start="100.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="ground.waveSpeed" valueReference="39" description="Apparent seismic wave speed c along the span" causality="parameter" variability="fixed">
      <Real unit="m/s" min="1.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="ground.rightFromLag" valueReference="40" description="Right tower = left tower delayed by span / waveSpeed (else its own input)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="ground.extrapolateHeldInputs" valueReference="41" description="An input set without its derivative continues over the step at the rate of its last two values (first-order hold); else it is held" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="solver.timeStep" valueReference="42" description="Internal time step; 0: automatic (solver.internalStep gives the step used), else at least 1e-6 s" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="solver.tolerance" valueReference="43" description="Tolerance on the RMS unbalanced force of eq. 40" causality="parameter" variability="fixed">
      <Real unit="N" min="1e-12" max="1000000.0" start="0.001"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="solver.maxIterations" valueReference="44" description="Iteration cap per internal step" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="50"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="solver.newmarkGamma" valueReference="45" description="Newmark gamma (0.5: average acceleration)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.5" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="solver.newmarkBeta" valueReference="46" description="Newmark beta (0.25: average acceleration; at least gamma / 2)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.25" max="1.0" start="0.25"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="bridge.frequency[1]" valueReference="47" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="bridge.frequency[2]" valueReference="48" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="bridge.frequency[3]" valueReference="49" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="bridge.frequency[4]" valueReference="50" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="bridge.frequency[5]" valueReference="51" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="bridge.frequency[6]" valueReference="52" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="bridge.cableTension" valueReference="53" description="Dead-load horizontal cable tension T (eq. 2), 0 without cable" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="train.resonantSpeed[1]" valueReference="54" description="Resonant speed f1 (d1 + d2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="train.resonantSpeed[2]" valueReference="55" description="Resonant speed f2 (d1 + d2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="train.crossingStart" valueReference="56" description="Start of the crossing window of the maxima: the first mass enters the span" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="train.crossingEnd" valueReference="57" description="End of the crossing window of the maxima: the last mass leaves the span" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="ground.displacementLeft" valueReference="58" description="Horizontal displacement of the left tower (positive toward the right tower)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="ground.displacementRight" valueReference="59" description="Horizontal displacement of the right tower (positive toward the right tower)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="vehicle[1].gap" valueReference="60" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="vehicle[1].acceleration" valueReference="61" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="vehicle[1].displacement" valueReference="62" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="vehicle[1].velocity" valueReference="63" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="vehicle[1].position" valueReference="64" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="vehicle[1].levitationForce" valueReference="65" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="vehicle[1].actuatorForce" valueReference="66" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="vehicle[1].constraintForce" valueReference="67" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="vehicle[1].controlEffort" valueReference="68" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="vehicle[1].current" valueReference="69" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="vehicle[1].voltage" valueReference="70" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="vehicle[1].rule" valueReference="71" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="vehicle[2].gap" valueReference="72" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="vehicle[2].acceleration" valueReference="73" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="vehicle[2].displacement" valueReference="74" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="vehicle[2].velocity" valueReference="75" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="vehicle[2].position" valueReference="76" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="vehicle[2].levitationForce" valueReference="77" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="vehicle[2].actuatorForce" valueReference="78" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="vehicle[2].constraintForce" valueReference="79" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="vehicle[2].controlEffort" valueReference="80" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="vehicle[2].current" valueReference="81" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="vehicle[2].voltage" valueReference="82" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="vehicle[2].rule" valueReference="83" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="vehicle[3].gap" valueReference="84" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="vehicle[3].acceleration" valueReference="85" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="vehicle[3].displacement" valueReference="86" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="vehicle[3].velocity" valueReference="87" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="vehicle[3].position" valueReference="88" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="vehicle[3].levitationForce" valueReference="89" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="vehicle[3].actuatorForce" valueReference="90" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="vehicle[3].constraintForce" valueReference="91" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="vehicle[3].controlEffort" valueReference="92" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="vehicle[3].current" valueReference="93" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="vehicle[3].voltage" valueReference="94" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="vehicle[3].rule" valueReference="95" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="vehicle[4].gap" valueReference="96" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="vehicle[4].acceleration" valueReference="97" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="vehicle[4].displacement" valueReference="98" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="vehicle[4].velocity" valueReference="99" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="vehicle[4].position" valueReference="100" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="vehicle[4].levitationForce" valueReference="101" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="vehicle[4].actuatorForce" valueReference="102" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="vehicle[4].constraintForce" valueReference="103" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="vehicle[4].controlEffort" valueReference="104" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="vehicle[4].current" valueReference="105" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 107 -->
    <ScalarVariable name="vehicle[4].voltage" valueReference="106" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 108 -->
    <ScalarVariable name="vehicle[4].rule" valueReference="107" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 109 -->
    <ScalarVariable name="vehicle[5].gap" valueReference="108" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 110 -->
    <ScalarVariable name="vehicle[5].acceleration" valueReference="109" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 111 -->
    <ScalarVariable name="vehicle[5].displacement" valueReference="110" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 112 -->
    <ScalarVariable name="vehicle[5].velocity" valueReference="111" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 113 -->
    <ScalarVariable name="vehicle[5].position" valueReference="112" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 114 -->
    <ScalarVariable name="vehicle[5].levitationForce" valueReference="113" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 115 -->
    <ScalarVariable name="vehicle[5].actuatorForce" valueReference="114" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 116 -->
    <ScalarVariable name="vehicle[5].constraintForce" valueReference="115" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 117 -->
    <ScalarVariable name="vehicle[5].controlEffort" valueReference="116" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 118 -->
    <ScalarVariable name="vehicle[5].current" valueReference="117" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 119 -->
    <ScalarVariable name="vehicle[5].voltage" valueReference="118" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 120 -->
    <ScalarVariable name="vehicle[5].rule" valueReference="119" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 121 -->
    <ScalarVariable name="vehicle[6].gap" valueReference="120" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 122 -->
    <ScalarVariable name="vehicle[6].acceleration" valueReference="121" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 123 -->
    <ScalarVariable name="vehicle[6].displacement" valueReference="122" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 124 -->
    <ScalarVariable name="vehicle[6].velocity" valueReference="123" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 125 -->
    <ScalarVariable name="vehicle[6].position" valueReference="124" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 126 -->
    <ScalarVariable name="vehicle[6].levitationForce" valueReference="125" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 127 -->
    <ScalarVariable name="vehicle[6].actuatorForce" valueReference="126" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 128 -->
    <ScalarVariable name="vehicle[6].constraintForce" valueReference="127" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 129 -->
    <ScalarVariable name="vehicle[6].controlEffort" valueReference="128" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 130 -->
    <ScalarVariable name="vehicle[6].current" valueReference="129" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 131 -->
    <ScalarVariable name="vehicle[6].voltage" valueReference="130" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 132 -->
    <ScalarVariable name="vehicle[6].rule" valueReference="131" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 133 -->
    <ScalarVariable name="vehicle[7].gap" valueReference="132" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 134 -->
    <ScalarVariable name="vehicle[7].acceleration" valueReference="133" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 135 -->
    <ScalarVariable name="vehicle[7].displacement" valueReference="134" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 136 -->
    <ScalarVariable name="vehicle[7].velocity" valueReference="135" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 137 -->
    <ScalarVariable name="vehicle[7].position" valueReference="136" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 138 -->
    <ScalarVariable name="vehicle[7].levitationForce" valueReference="137" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 139 -->
    <ScalarVariable name="vehicle[7].actuatorForce" valueReference="138" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 140 -->
    <ScalarVariable name="vehicle[7].constraintForce" valueReference="139" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 141 -->
    <ScalarVariable name="vehicle[7].controlEffort" valueReference="140" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 142 -->
    <ScalarVariable name="vehicle[7].current" valueReference="141" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 143 -->
    <ScalarVariable name="vehicle[7].voltage" valueReference="142" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 144 -->
    <ScalarVariable name="vehicle[7].rule" valueReference="143" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 145 -->
    <ScalarVariable name="vehicle[8].gap" valueReference="144" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 146 -->
    <ScalarVariable name="vehicle[8].acceleration" valueReference="145" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 147 -->
    <ScalarVariable name="vehicle[8].displacement" valueReference="146" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 148 -->
    <ScalarVariable name="vehicle[8].velocity" valueReference="147" description="Vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 149 -->
    <ScalarVariable name="vehicle[8].position" valueReference="148" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 150 -->
    <ScalarVariable name="vehicle[8].levitationForce" valueReference="149" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 151 -->
    <ScalarVariable name="vehicle[8].actuatorForce" valueReference="150" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 152 -->
    <ScalarVariable name="vehicle[8].constraintForce" valueReference="151" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 153 -->
    <ScalarVariable name="vehicle[8].controlEffort" valueReference="152" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 154 -->
    <ScalarVariable name="vehicle[8].current" valueReference="153" description="Control current i" causality="output" variability="continuous" initial="calculated">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- Index 155 -->
    <ScalarVariable name="vehicle[8].voltage" valueReference="154" description="Control voltage V" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- Index 156 -->
    <ScalarVariable name="vehicle[8].rule" valueReference="155" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 157 -->
    <ScalarVariable name="bridge.midspanDeflection" valueReference="156" description="Deflection u(L/2), upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 158 -->
    <ScalarVariable name="bridge.midspanAcceleration" valueReference="157" description="Acceleration at mid-span" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 159 -->
    <ScalarVariable name="bridge.deflection[1]" valueReference="158" description="Deflection at x/L = 1/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 160 -->
    <ScalarVariable name="bridge.deflection[2]" valueReference="159" description="Deflection at x/L = 2/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 161 -->
    <ScalarVariable name="bridge.deflection[3]" valueReference="160" description="Deflection at x/L = 3/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 162 -->
    <ScalarVariable name="bridge.deflection[4]" valueReference="161" description="Deflection at x/L = 4/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 163 -->
    <ScalarVariable name="bridge.deflection[5]" valueReference="162" description="Deflection at x/L = 5/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 164 -->
    <ScalarVariable name="bridge.deflection[6]" valueReference="163" description="Deflection at x/L = 6/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 165 -->
    <ScalarVariable name="bridge.deflection[7]" valueReference="164" description="Deflection at x/L = 7/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 166 -->
    <ScalarVariable name="bridge.deflection[8]" valueReference="165" description="Deflection at x/L = 8/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 167 -->
    <ScalarVariable name="bridge.deflection[9]" valueReference="166" description="Deflection at x/L = 9/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 168 -->
    <ScalarVariable name="bridge.deflection[10]" valueReference="167" description="Deflection at x/L = 10/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 169 -->
    <ScalarVariable name="bridge.deflection[11]" valueReference="168" description="Deflection at x/L = 11/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 170 -->
    <ScalarVariable name="bridge.deflection[12]" valueReference="169" description="Deflection at x/L = 12/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 171 -->
    <ScalarVariable name="bridge.deflection[13]" valueReference="170" description="Deflection at x/L = 13/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 172 -->
    <ScalarVariable name="bridge.deflection[14]" valueReference="171" description="Deflection at x/L = 14/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 173 -->
    <ScalarVariable name="bridge.deflection[15]" valueReference="172" description="Deflection at x/L = 15/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 174 -->
    <ScalarVariable name="bridge.deflection[16]" valueReference="173" description="Deflection at x/L = 16/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 175 -->
    <ScalarVariable name="bridge.deflection[17]" valueReference="174" description="Deflection at x/L = 17/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 176 -->
    <ScalarVariable name="bridge.deflection[18]" valueReference="175" description="Deflection at x/L = 18/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 177 -->
    <ScalarVariable name="bridge.deflection[19]" valueReference="176" description="Deflection at x/L = 19/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 178 -->
    <ScalarVariable name="bridge.acceleration[1]" valueReference="177" description="Acceleration at x/L = 1/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 179 -->
    <ScalarVariable name="bridge.acceleration[2]" valueReference="178" description="Acceleration at x/L = 2/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 180 -->
    <ScalarVariable name="bridge.acceleration[3]" valueReference="179" description="Acceleration at x/L = 3/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 181 -->
    <ScalarVariable name="bridge.acceleration[4]" valueReference="180" description="Acceleration at x/L = 4/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 182 -->
    <ScalarVariable name="bridge.acceleration[5]" valueReference="181" description="Acceleration at x/L = 5/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 183 -->
    <ScalarVariable name="bridge.acceleration[6]" valueReference="182" description="Acceleration at x/L = 6/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 184 -->
    <ScalarVariable name="bridge.acceleration[7]" valueReference="183" description="Acceleration at x/L = 7/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 185 -->
    <ScalarVariable name="bridge.acceleration[8]" valueReference="184" description="Acceleration at x/L = 8/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 186 -->
    <ScalarVariable name="bridge.acceleration[9]" valueReference="185" description="Acceleration at x/L = 9/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 187 -->
    <ScalarVariable name="bridge.acceleration[10]" valueReference="186" description="Acceleration at x/L = 10/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 188 -->
    <ScalarVariable name="bridge.acceleration[11]" valueReference="187" description="Acceleration at x/L = 11/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 189 -->
    <ScalarVariable name="bridge.acceleration[12]" valueReference="188" description="Acceleration at x/L = 12/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 190 -->
    <ScalarVariable name="bridge.acceleration[13]" valueReference="189" description="Acceleration at x/L = 13/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 191 -->
    <ScalarVariable name="bridge.acceleration[14]" valueReference="190" description="Acceleration at x/L = 14/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 192 -->
    <ScalarVariable name="bridge.acceleration[15]" valueReference="191" description="Acceleration at x/L = 15/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 193 -->
    <ScalarVariable name="bridge.acceleration[16]" valueReference="192" description="Acceleration at x/L = 16/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 194 -->
    <ScalarVariable name="bridge.acceleration[17]" valueReference="193" description="Acceleration at x/L = 17/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 195 -->
    <ScalarVariable name="bridge.acceleration[18]" valueReference="194" description="Acceleration at x/L = 18/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 196 -->
    <ScalarVariable name="bridge.acceleration[19]" valueReference="195" description="Acceleration at x/L = 19/20" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 197 -->
    <ScalarVariable name="bridge.maxAcceleration[1]" valueReference="196" description="Largest |acceleration| at x/L = 1/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 198 -->
    <ScalarVariable name="bridge.maxAcceleration[2]" valueReference="197" description="Largest |acceleration| at x/L = 2/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 199 -->
    <ScalarVariable name="bridge.maxAcceleration[3]" valueReference="198" description="Largest |acceleration| at x/L = 3/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 200 -->
    <ScalarVariable name="bridge.maxAcceleration[4]" valueReference="199" description="Largest |acceleration| at x/L = 4/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 201 -->
    <ScalarVariable name="bridge.maxAcceleration[5]" valueReference="200" description="Largest |acceleration| at x/L = 5/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 202 -->
    <ScalarVariable name="bridge.maxAcceleration[6]" valueReference="201" description="Largest |acceleration| at x/L = 6/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 203 -->
    <ScalarVariable name="bridge.maxAcceleration[7]" valueReference="202" description="Largest |acceleration| at x/L = 7/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 204 -->
    <ScalarVariable name="bridge.maxAcceleration[8]" valueReference="203" description="Largest |acceleration| at x/L = 8/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 205 -->
    <ScalarVariable name="bridge.maxAcceleration[9]" valueReference="204" description="Largest |acceleration| at x/L = 9/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 206 -->
    <ScalarVariable name="bridge.maxAcceleration[10]" valueReference="205" description="Largest |acceleration| at x/L = 10/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 207 -->
    <ScalarVariable name="bridge.maxAcceleration[11]" valueReference="206" description="Largest |acceleration| at x/L = 11/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 208 -->
    <ScalarVariable name="bridge.maxAcceleration[12]" valueReference="207" description="Largest |acceleration| at x/L = 12/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 209 -->
    <ScalarVariable name="bridge.maxAcceleration[13]" valueReference="208" description="Largest |acceleration| at x/L = 13/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 210 -->
    <ScalarVariable name="bridge.maxAcceleration[14]" valueReference="209" description="Largest |acceleration| at x/L = 14/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 211 -->
    <ScalarVariable name="bridge.maxAcceleration[15]" valueReference="210" description="Largest |acceleration| at x/L = 15/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 212 -->
    <ScalarVariable name="bridge.maxAcceleration[16]" valueReference="211" description="Largest |acceleration| at x/L = 16/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 213 -->
    <ScalarVariable name="bridge.maxAcceleration[17]" valueReference="212" description="Largest |acceleration| at x/L = 17/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 214 -->
    <ScalarVariable name="bridge.maxAcceleration[18]" valueReference="213" description="Largest |acceleration| at x/L = 18/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 215 -->
    <ScalarVariable name="bridge.maxAcceleration[19]" valueReference="214" description="Largest |acceleration| at x/L = 19/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 216 -->
    <ScalarVariable name="bridge.cableTensionIncrement" valueReference="215" description="Cable tension increment Delta T (eq. 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 217 -->
    <ScalarVariable name="train.maxAcceleration" valueReference="216" description="Largest |acceleration| of any mass over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 218 -->
    <ScalarVariable name="train.minGap" valueReference="217" description="Smallest gap of any mass over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 219 -->
    <ScalarVariable name="train.maxGap" valueReference="218" description="Largest gap of any mass over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 220 -->
    <ScalarVariable name="train.maxControlEffort" valueReference="219" description="Largest |G - p0 + f| / p0 over the crossing (= a_v,max / g: the mass row makes G - p0 + f = M y&apos;&apos;)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 221 -->
    <ScalarVariable name="train.maxConstraintForce" valueReference="220" description="Largest |F_c| of any mass over the crossing: what the rule base spends to hold the limits" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 222 -->
    <ScalarVariable name="train.comfortExceedanceTime" valueReference="221" description="Time with |acceleration| &gt; a_max over the crossing, summed over the masses (rule base on or off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 223 -->
    <ScalarVariable name="train.previewFallbacks" valueReference="222" description="Mass-steps in which the predictive layer&apos;s plan left the band ahead (no ride within its bounds kept it; the backstop held the band)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 224 -->
    <ScalarVariable name="train.maxActuatorEffort" valueReference="223" description="Largest |f| / p0 over the crossing (Fig. 16 Delta F)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 225 -->
    <ScalarVariable name="train.maxLevitationEffort" valueReference="224" description="Largest |G - p0| / p0 over the crossing (Fig. 16 Delta G)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 226 -->
    <ScalarVariable name="train.accelerationExceedances" valueReference="225" description="Mass-steps beyond a_max under the rule base (rule 4: the gap wins)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 227 -->
    <ScalarVariable name="bridge.maxMidspanAcceleration" valueReference="226" description="Largest |acceleration| at mid-span over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 228 -->
    <ScalarVariable name="solver.iterations" valueReference="227" description="Iterations of the last internal step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 229 -->
    <ScalarVariable name="solver.maxStepIterations" valueReference="228" description="Most iterations of any internal step of the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 230 -->
    <ScalarVariable name="solver.residual" valueReference="229" description="RMS unbalanced force of the last internal step (eq. 40)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 231 -->
    <ScalarVariable name="solver.exactBeam" valueReference="230" description="Integrate the beam&apos;s modes exactly over each step (false: Newmark&apos;s rule, as the masses)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- Index 232 -->
    <ScalarVariable name="solver.internalStep" valueReference="231" description="Internal step in use: solver.timeStep, or the automatic step when that is 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 233 -->
    <ScalarVariable name="bridge.deckBand" valueReference="232" description="Top of the EN 1990 A2.4.4.2.1 band of the deck acceleration, max(30 Hz, 1.5 f1, f3)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- Index 234 -->
    <ScalarVariable name="bridge.maxDeckAcceleration" valueReference="233" description="Largest |deck acceleration| in the EN 1990 A2.4.4.2.1 band over the stations and the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 235 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[1]" valueReference="234" description="Largest |acceleration| in the EN 1990 band at x/L = 1/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 236 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[2]" valueReference="235" description="Largest |acceleration| in the EN 1990 band at x/L = 2/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 237 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[3]" valueReference="236" description="Largest |acceleration| in the EN 1990 band at x/L = 3/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 238 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[4]" valueReference="237" description="Largest |acceleration| in the EN 1990 band at x/L = 4/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 239 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[5]" valueReference="238" description="Largest |acceleration| in the EN 1990 band at x/L = 5/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 240 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[6]" valueReference="239" description="Largest |acceleration| in the EN 1990 band at x/L = 6/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 241 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[7]" valueReference="240" description="Largest |acceleration| in the EN 1990 band at x/L = 7/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 242 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[8]" valueReference="241" description="Largest |acceleration| in the EN 1990 band at x/L = 8/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 243 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[9]" valueReference="242" description="Largest |acceleration| in the EN 1990 band at x/L = 9/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 244 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[10]" valueReference="243" description="Largest |acceleration| in the EN 1990 band at x/L = 10/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 245 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[11]" valueReference="244" description="Largest |acceleration| in the EN 1990 band at x/L = 11/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 246 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[12]" valueReference="245" description="Largest |acceleration| in the EN 1990 band at x/L = 12/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 247 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[13]" valueReference="246" description="Largest |acceleration| in the EN 1990 band at x/L = 13/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 248 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[14]" valueReference="247" description="Largest |acceleration| in the EN 1990 band at x/L = 14/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 249 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[15]" valueReference="248" description="Largest |acceleration| in the EN 1990 band at x/L = 15/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 250 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[16]" valueReference="249" description="Largest |acceleration| in the EN 1990 band at x/L = 16/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 251 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[17]" valueReference="250" description="Largest |acceleration| in the EN 1990 band at x/L = 17/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 252 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[18]" valueReference="251" description="Largest |acceleration| in the EN 1990 band at x/L = 18/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 253 -->
    <ScalarVariable name="bridge.maxDeckAcceleration[19]" valueReference="252" description="Largest |acceleration| in the EN 1990 band at x/L = 19/20 over the crossing" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 254 -->
    <ScalarVariable name="vehicle[1].comfortRms" valueReference="253" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 255 -->
    <ScalarVariable name="vehicle[1].maxComfortRms" valueReference="254" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 256 -->
    <ScalarVariable name="vehicle[2].comfortRms" valueReference="255" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 257 -->
    <ScalarVariable name="vehicle[2].maxComfortRms" valueReference="256" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 258 -->
    <ScalarVariable name="vehicle[3].comfortRms" valueReference="257" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 259 -->
    <ScalarVariable name="vehicle[3].maxComfortRms" valueReference="258" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 260 -->
    <ScalarVariable name="vehicle[4].comfortRms" valueReference="259" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 261 -->
    <ScalarVariable name="vehicle[4].maxComfortRms" valueReference="260" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 262 -->
    <ScalarVariable name="vehicle[5].comfortRms" valueReference="261" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 263 -->
    <ScalarVariable name="vehicle[5].maxComfortRms" valueReference="262" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 264 -->
    <ScalarVariable name="vehicle[6].comfortRms" valueReference="263" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 265 -->
    <ScalarVariable name="vehicle[6].maxComfortRms" valueReference="264" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 266 -->
    <ScalarVariable name="vehicle[7].comfortRms" valueReference="265" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 267 -->
    <ScalarVariable name="vehicle[7].maxComfortRms" valueReference="266" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 268 -->
    <ScalarVariable name="vehicle[8].comfortRms" valueReference="267" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 269 -->
    <ScalarVariable name="vehicle[8].maxComfortRms" valueReference="268" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 270 -->
    <ScalarVariable name="train.maxComfortRms" valueReference="269" description="Largest ISO 2631-1 W_k running r.m.s. of any mass over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 271 -->
    <ScalarVariable name="ground.verticalDisplacementLeft" valueReference="270" description="Vertical displacement of the left tower (upward); the deck&apos;s end and the cable&apos;s follow it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 272 -->
    <ScalarVariable name="ground.verticalDisplacementRight" valueReference="271" description="Vertical displacement of the right tower (upward); the deck&apos;s end and the cable&apos;s follow it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
