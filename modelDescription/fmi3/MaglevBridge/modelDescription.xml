<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="MaglevBridge" instantiationToken="{38be5d13-4dac-8479-a86b-6c4fd5a2eed8}" description="EDS maglev masses with hybrid LQR+PID control and a constraint rule base crossing a suspension bridge shaken by horizontal and vertical ground motion (Yau&apos;s model, with vertical support motion; see documentation/index.html)" author="maglev-bridge developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="maglev_bridge 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="MaglevBridge" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusWarning" description="Messages of calls returning fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls returning fmi3Discard"/>
    <Category name="logStatusError" description="Messages of calls returning fmi3Error"/>
    <Category name="logStatusFatal" description="Messages of calls returning fmi3Fatal"/>
    <Category name="logCalls" description="Trace of every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="4.4" stepSize="0.005"/>
  <ModelVariables>
    <Float64 name="bridge.span" valueReference="0" description="Span L between the towers" causality="parameter" variability="fixed" unit="m" min="1.0" max="5000.0" start="80.0"/>
    <Float64 name="bridge.bendingStiffness" valueReference="1" description="Flexural rigidity EI of the girder" causality="parameter" variability="fixed" unit="N.m2" min="1000.0" max="100000000000000.0" start="29600000000.0"/>
    <Float64 name="bridge.massPerLength" valueReference="2" description="Mass m of beam and cable per length (its weight is the cable&apos;s dead load)" causality="parameter" variability="fixed" unit="kg/m" min="1.0" max="1000000.0" start="5000.0"/>
    <Float64 name="bridge.damping" valueReference="3" description="Viscous damping c per length" causality="parameter" variability="fixed" unit="N.s/m2" min="0.0" max="100000000.0" start="1880.0"/>
    <Float64 name="bridge.cableAxialStiffness" valueReference="4" description="Cable axial stiffness Ec Ac" causality="parameter" variability="fixed" unit="N" min="1000.0" max="100000000000000.0" start="16000000000.0"/>
    <Float64 name="bridge.cableSag" valueReference="5" description="Cable sag y0 at mid-span (less than the span)" causality="parameter" variability="fixed" unit="m" min="0.001" max="1000.0" start="8.8"/>
    <Boolean name="bridge.cable" valueReference="6" description="Suspension cable present; false leaves a plain simply supported beam" causality="parameter" variability="fixed" start="true"/>
    <Int32 name="bridge.modes" valueReference="7" description="Number N of Galerkin sine modes" causality="parameter" variability="fixed" min="1" max="1024" start="16"/>
    <Int32 name="train.cars" valueReference="8" description="Number of cars (cars x massesPerCar &lt;= vehicle slots)" causality="parameter" variability="fixed" min="1" max="8" start="4"/>
    <Int32 name="train.massesPerCar" valueReference="9" description="Lumped masses per car: 2 (the paper) or 1" causality="parameter" variability="fixed" min="1" max="2" start="2"/>
    <Float64 name="train.intraCarSpacing" valueReference="10" description="Spacing d1 of the two masses of a car" causality="parameter" variability="fixed" unit="m" min="0.1" max="200.0" start="20.0"/>
    <Float64 name="train.interCarSpacing" valueReference="11" description="Spacing d2 between the rear mass of a car and the front mass of the next" causality="parameter" variability="fixed" unit="m" min="0.1" max="200.0" start="5.0"/>
    <Float64 name="train.speed" valueReference="12" description="Running speed v" causality="parameter" variability="fixed" unit="m/s" min="0.01" max="300.0" start="60.55555555555556"/>
    <Float64 name="train.entryTime" valueReference="13" description="Time t_g at which the first mass enters the bridge" causality="parameter" variability="fixed" unit="s" min="-10000000.0" max="10000000.0" start="0.5"/>
    <Boolean name="train.movingForces" valueReference="14" description="Replace the maglev masses by constant moving forces M g (verification)" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="vehicle.mass" valueReference="15" description="Lumped mass M = Mv + mw" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1000000.0" start="20000.0"/>
    <Float64 name="vehicle.nominalGap" valueReference="16" description="Nominal levitation gap h0" causality="parameter" variability="fixed" unit="m" min="0.0001" max="1.0" start="0.15"/>
    <Float64 name="vehicle.nominalCurrent" valueReference="17" description="Nominal control current i0" causality="parameter" variability="fixed" unit="A" min="0.001" max="100000.0" start="25.0"/>
    <Float64 name="vehicle.resistance" valueReference="18" description="Circuit resistance R0" causality="parameter" variability="fixed" unit="Ohm" min="1e-6" max="10000.0" start="1.0"/>
    <Float64 name="vehicle.inductanceFactor" valueReference="19" description="Factor in Gamma0 = 2 p0 (h0/i0)^2 x factor (1e-3: p0 in kN, docs/INTERPRETATION.md)" causality="parameter" variability="fixed" unit="1" min="1e-9" max="1.0" start="0.001"/>
    <Float64 name="control.lqrStateWeight" valueReference="20" description="LQR state weight k_b" causality="parameter" variability="fixed" unit="N/m" min="0.001" max="1000000000000.0" start="100000.0"/>
    <Float64 name="control.lqrControlWeight" valueReference="21" description="LQR control weight R" causality="parameter" variability="fixed" unit="m/N" min="1e-12" max="1000.0" start="1e-5"/>
    <Float64 name="control.Kp" valueReference="22" description="PID proportional gain" causality="parameter" variability="fixed" unit="V.m/A" min="0.0" max="1000000.0" start="0.72"/>
    <Float64 name="control.Ki" valueReference="23" description="PID integral gain" causality="parameter" variability="fixed" unit="V.m/(A.s)" min="0.0" max="1000000.0" start="4.65"/>
    <Float64 name="control.Kd" valueReference="24" description="PID derivative gain" causality="parameter" variability="fixed" unit="V.s.m/A" min="0.0" max="1000000.0" start="0.047"/>
    <Boolean name="control.constraints" valueReference="25" description="Constraint rule base (eqs 26-34) active" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="control.maxAcceleration" valueReference="26" description="Acceleration limit a_max of rules 3 and 4" causality="parameter" variability="fixed" unit="m/s2" min="0.001" max="100.0" start="0.5"/>
    <Float64 name="control.gapBand" valueReference="27" description="Half-width dh of the gap band [h0 - dh, h0 + dh] (less than h0)" causality="parameter" variability="fixed" unit="m" min="1e-5" max="1.0" start="0.02"/>
    <Float64 name="control.previewHorizon" valueReference="28" description="Preview horizon of the predictive constraint layer (0: the reactive rule base)" causality="parameter" variability="fixed" unit="s" min="0.0" max="5.0" start="0.4"/>
    <Float64 name="control.maxJerk" valueReference="29" description="Largest rate of change of a mass&apos;s acceleration under the predictive layer (the plan&apos;s safety wins)" causality="parameter" variability="fixed" unit="m/s3" min="0.001" max="1000000.0" start="40.0"/>
    <Float64 name="control.rideFrequency" valueReference="30" description="Natural frequency of the predictive layer&apos;s ride target: rest at the height the band ahead admits with the least excursion (0: the LQR&apos;s comfort target)" causality="parameter" variability="fixed" unit="Hz" min="0.0" max="20.0" start="0.8"/>
    <Float64 name="control.inputNoise" valueReference="31" description="Standard deviation of the noise on each tower-input sample that the predictive layer&apos;s estimator of the towers&apos; motion assumes" causality="parameter" variability="fixed" unit="m" min="1e-9" max="1.0" start="0.0001"/>
    <Boolean name="track.irregularity" valueReference="32" description="Guide-rail irregularity from the FRA class-6 PSD applied" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="track.seed" valueReference="33" description="Seed of the irregularity&apos;s random phases" causality="parameter" variability="fixed" min="0" max="2147483647" start="1"/>
    <Float64 name="track.roughness" valueReference="34" description="PSD coefficient A_v" causality="parameter" variability="fixed" unit="m2.rad/m" min="1e-15" max="0.01" start="1.5e-7"/>
    <Float64 name="track.lowCorner" valueReference="35" description="PSD corner omega_r" causality="parameter" variability="fixed" unit="rad/m" min="1e-9" max="100.0" start="2.06e-6"/>
    <Float64 name="track.highCorner" valueReference="36" description="PSD corner omega_c" causality="parameter" variability="fixed" unit="rad/m" min="1e-9" max="100.0" start="0.825"/>
    <Float64 name="track.minWavelength" valueReference="37" description="Shortest generated wavelength" causality="parameter" variability="fixed" unit="m" min="0.2" max="2000.0" start="1.0"/>
    <Float64 name="track.maxWavelength" valueReference="38" description="Longest generated wavelength (more than minWavelength)" causality="parameter" variability="fixed" unit="m" min="0.2" max="2000.0" start="100.0"/>
    <Float64 name="ground.waveSpeed" valueReference="39" description="Apparent seismic wave speed c along the span" causality="parameter" variability="fixed" unit="m/s" min="1.0" max="100000.0" start="1000.0"/>
    <Boolean name="ground.rightFromLag" valueReference="40" description="Right tower = left tower delayed by span / waveSpeed (else its own input)" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="ground.extrapolateHeldInputs" valueReference="41" description="An input set without its derivative continues over the step at the rate of its last two values (first-order hold); else it is held" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="solver.timeStep" valueReference="42" description="Internal time step; 0: automatic (solver.internalStep gives the step used), else at least 1e-6 s" causality="parameter" variability="fixed" unit="s" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="solver.tolerance" valueReference="43" description="Tolerance on the RMS unbalanced force of eq. 40" causality="parameter" variability="fixed" unit="N" min="1e-12" max="1000000.0" start="0.001"/>
    <Int32 name="solver.maxIterations" valueReference="44" description="Iteration cap per internal step" causality="parameter" variability="fixed" min="1" max="10000" start="50"/>
    <Float64 name="solver.newmarkGamma" valueReference="45" description="Newmark gamma (0.5: average acceleration)" causality="parameter" variability="fixed" unit="1" min="0.5" max="1.0" start="0.5"/>
    <Float64 name="solver.newmarkBeta" valueReference="46" description="Newmark beta (0.25: average acceleration; at least gamma / 2)" causality="parameter" variability="fixed" unit="1" min="0.25" max="1.0" start="0.25"/>
    <Float64 name="bridge.frequency[1]" valueReference="47" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="bridge.frequency[2]" valueReference="48" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="bridge.frequency[3]" valueReference="49" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="bridge.frequency[4]" valueReference="50" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="bridge.frequency[5]" valueReference="51" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="bridge.frequency[6]" valueReference="52" description="Natural frequency of the coupled beam-cable system, ascending (0 beyond bridge.modes)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="bridge.cableTension" valueReference="53" description="Dead-load horizontal cable tension T (eq. 2), 0 without cable" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="train.resonantSpeed[1]" valueReference="54" description="Resonant speed f1 (d1 + d2)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s"/>
    <Float64 name="train.resonantSpeed[2]" valueReference="55" description="Resonant speed f2 (d1 + d2)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m/s"/>
    <Float64 name="train.crossingStart" valueReference="56" description="Start of the crossing window of the maxima: the first mass enters the span" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="train.crossingEnd" valueReference="57" description="End of the crossing window of the maxima: the last mass leaves the span" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="ground.displacementLeft" valueReference="58" description="Horizontal displacement of the left tower (positive toward the right tower)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="ground.displacementRight" valueReference="59" description="Horizontal displacement of the right tower (positive toward the right tower)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="vehicle[1].gap" valueReference="60" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[1].acceleration" valueReference="61" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[1].displacement" valueReference="62" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[1].velocity" valueReference="63" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[1].position" valueReference="64" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[1].levitationForce" valueReference="65" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[1].actuatorForce" valueReference="66" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[1].constraintForce" valueReference="67" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[1].controlEffort" valueReference="68" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[1].current" valueReference="69" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[1].voltage" valueReference="70" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[1].rule" valueReference="71" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle[2].gap" valueReference="72" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[2].acceleration" valueReference="73" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[2].displacement" valueReference="74" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[2].velocity" valueReference="75" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[2].position" valueReference="76" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[2].levitationForce" valueReference="77" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[2].actuatorForce" valueReference="78" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[2].constraintForce" valueReference="79" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[2].controlEffort" valueReference="80" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[2].current" valueReference="81" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[2].voltage" valueReference="82" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[2].rule" valueReference="83" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle[3].gap" valueReference="84" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[3].acceleration" valueReference="85" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[3].displacement" valueReference="86" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[3].velocity" valueReference="87" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[3].position" valueReference="88" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[3].levitationForce" valueReference="89" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[3].actuatorForce" valueReference="90" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[3].constraintForce" valueReference="91" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[3].controlEffort" valueReference="92" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[3].current" valueReference="93" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[3].voltage" valueReference="94" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[3].rule" valueReference="95" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle[4].gap" valueReference="96" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[4].acceleration" valueReference="97" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[4].displacement" valueReference="98" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[4].velocity" valueReference="99" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[4].position" valueReference="100" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[4].levitationForce" valueReference="101" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[4].actuatorForce" valueReference="102" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[4].constraintForce" valueReference="103" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[4].controlEffort" valueReference="104" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[4].current" valueReference="105" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[4].voltage" valueReference="106" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[4].rule" valueReference="107" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle[5].gap" valueReference="108" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[5].acceleration" valueReference="109" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[5].displacement" valueReference="110" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[5].velocity" valueReference="111" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[5].position" valueReference="112" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[5].levitationForce" valueReference="113" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[5].actuatorForce" valueReference="114" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[5].constraintForce" valueReference="115" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[5].controlEffort" valueReference="116" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[5].current" valueReference="117" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[5].voltage" valueReference="118" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[5].rule" valueReference="119" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle[6].gap" valueReference="120" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[6].acceleration" valueReference="121" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[6].displacement" valueReference="122" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[6].velocity" valueReference="123" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[6].position" valueReference="124" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[6].levitationForce" valueReference="125" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[6].actuatorForce" valueReference="126" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[6].constraintForce" valueReference="127" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[6].controlEffort" valueReference="128" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[6].current" valueReference="129" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[6].voltage" valueReference="130" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[6].rule" valueReference="131" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle[7].gap" valueReference="132" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[7].acceleration" valueReference="133" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[7].displacement" valueReference="134" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[7].velocity" valueReference="135" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[7].position" valueReference="136" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[7].levitationForce" valueReference="137" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[7].actuatorForce" valueReference="138" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[7].constraintForce" valueReference="139" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[7].controlEffort" valueReference="140" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[7].current" valueReference="141" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[7].voltage" valueReference="142" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[7].rule" valueReference="143" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="vehicle[8].gap" valueReference="144" description="Levitation gap h = h0 + y - u + r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[8].acceleration" valueReference="145" description="Vertical acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[8].displacement" valueReference="146" description="Vertical displacement y (upward)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[8].velocity" valueReference="147" description="Vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vehicle[8].position" valueReference="148" description="Position x along the bridge (negative before entry)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vehicle[8].levitationForce" valueReference="149" description="Levitation force G = K0 (i/h)^2" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[8].actuatorForce" valueReference="150" description="Actuator force f = LQR force + constraint force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[8].constraintForce" valueReference="151" description="Constraint force F_c of the rule base (Lagrange multipliers, eqs 29-34)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="vehicle[8].controlEffort" valueReference="152" description="Control effort (G - p0 + f) / p0" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="vehicle[8].current" valueReference="153" description="Control current i" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="vehicle[8].voltage" valueReference="154" description="Control voltage V" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Int32 name="vehicle[8].rule" valueReference="155" description="Active rule of eq. 27 (1 = free)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="bridge.midspanDeflection" valueReference="156" description="Deflection u(L/2), upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.midspanAcceleration" valueReference="157" description="Acceleration at mid-span" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.deflection[1]" valueReference="158" description="Deflection at x/L = 1/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[2]" valueReference="159" description="Deflection at x/L = 2/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[3]" valueReference="160" description="Deflection at x/L = 3/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[4]" valueReference="161" description="Deflection at x/L = 4/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[5]" valueReference="162" description="Deflection at x/L = 5/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[6]" valueReference="163" description="Deflection at x/L = 6/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[7]" valueReference="164" description="Deflection at x/L = 7/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[8]" valueReference="165" description="Deflection at x/L = 8/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[9]" valueReference="166" description="Deflection at x/L = 9/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[10]" valueReference="167" description="Deflection at x/L = 10/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[11]" valueReference="168" description="Deflection at x/L = 11/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[12]" valueReference="169" description="Deflection at x/L = 12/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[13]" valueReference="170" description="Deflection at x/L = 13/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[14]" valueReference="171" description="Deflection at x/L = 14/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[15]" valueReference="172" description="Deflection at x/L = 15/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[16]" valueReference="173" description="Deflection at x/L = 16/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[17]" valueReference="174" description="Deflection at x/L = 17/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[18]" valueReference="175" description="Deflection at x/L = 18/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.deflection[19]" valueReference="176" description="Deflection at x/L = 19/20, upward from the state at rest: with the towers&apos; vertical motion" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bridge.acceleration[1]" valueReference="177" description="Acceleration at x/L = 1/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[2]" valueReference="178" description="Acceleration at x/L = 2/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[3]" valueReference="179" description="Acceleration at x/L = 3/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[4]" valueReference="180" description="Acceleration at x/L = 4/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[5]" valueReference="181" description="Acceleration at x/L = 5/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[6]" valueReference="182" description="Acceleration at x/L = 6/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[7]" valueReference="183" description="Acceleration at x/L = 7/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[8]" valueReference="184" description="Acceleration at x/L = 8/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[9]" valueReference="185" description="Acceleration at x/L = 9/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[10]" valueReference="186" description="Acceleration at x/L = 10/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[11]" valueReference="187" description="Acceleration at x/L = 11/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[12]" valueReference="188" description="Acceleration at x/L = 12/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[13]" valueReference="189" description="Acceleration at x/L = 13/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[14]" valueReference="190" description="Acceleration at x/L = 14/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[15]" valueReference="191" description="Acceleration at x/L = 15/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[16]" valueReference="192" description="Acceleration at x/L = 16/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[17]" valueReference="193" description="Acceleration at x/L = 17/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[18]" valueReference="194" description="Acceleration at x/L = 18/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.acceleration[19]" valueReference="195" description="Acceleration at x/L = 19/20" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[1]" valueReference="196" description="Largest |acceleration| at x/L = 1/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[2]" valueReference="197" description="Largest |acceleration| at x/L = 2/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[3]" valueReference="198" description="Largest |acceleration| at x/L = 3/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[4]" valueReference="199" description="Largest |acceleration| at x/L = 4/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[5]" valueReference="200" description="Largest |acceleration| at x/L = 5/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[6]" valueReference="201" description="Largest |acceleration| at x/L = 6/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[7]" valueReference="202" description="Largest |acceleration| at x/L = 7/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[8]" valueReference="203" description="Largest |acceleration| at x/L = 8/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[9]" valueReference="204" description="Largest |acceleration| at x/L = 9/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[10]" valueReference="205" description="Largest |acceleration| at x/L = 10/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[11]" valueReference="206" description="Largest |acceleration| at x/L = 11/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[12]" valueReference="207" description="Largest |acceleration| at x/L = 12/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[13]" valueReference="208" description="Largest |acceleration| at x/L = 13/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[14]" valueReference="209" description="Largest |acceleration| at x/L = 14/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[15]" valueReference="210" description="Largest |acceleration| at x/L = 15/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[16]" valueReference="211" description="Largest |acceleration| at x/L = 16/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[17]" valueReference="212" description="Largest |acceleration| at x/L = 17/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[18]" valueReference="213" description="Largest |acceleration| at x/L = 18/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxAcceleration[19]" valueReference="214" description="Largest |acceleration| at x/L = 19/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.cableTensionIncrement" valueReference="215" description="Cable tension increment Delta T (eq. 5)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="train.maxAcceleration" valueReference="216" description="Largest |acceleration| of any mass over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="train.minGap" valueReference="217" description="Smallest gap of any mass over the crossing" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="train.maxGap" valueReference="218" description="Largest gap of any mass over the crossing" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="train.maxControlEffort" valueReference="219" description="Largest |G - p0 + f| / p0 over the crossing (= a_v,max / g: the mass row makes G - p0 + f = M y&apos;&apos;)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="train.maxConstraintForce" valueReference="220" description="Largest |F_c| of any mass over the crossing: what the rule base spends to hold the limits" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="train.comfortExceedanceTime" valueReference="221" description="Time with |acceleration| &gt; a_max over the crossing, summed over the masses (rule base on or off)" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Int32 name="train.previewFallbacks" valueReference="222" description="Mass-steps in which the predictive layer&apos;s plan left the band ahead (no ride within its bounds kept it; the backstop held the band)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="train.maxActuatorEffort" valueReference="223" description="Largest |f| / p0 over the crossing (Fig. 16 Delta F)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="train.maxLevitationEffort" valueReference="224" description="Largest |G - p0| / p0 over the crossing (Fig. 16 Delta G)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Int32 name="train.accelerationExceedances" valueReference="225" description="Mass-steps beyond a_max under the rule base (rule 4: the gap wins)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="bridge.maxMidspanAcceleration" valueReference="226" description="Largest |acceleration| at mid-span over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Int32 name="solver.iterations" valueReference="227" description="Iterations of the last internal step" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="solver.maxStepIterations" valueReference="228" description="Most iterations of any internal step of the last communication step" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="solver.residual" valueReference="229" description="RMS unbalanced force of the last internal step (eq. 40)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Boolean name="solver.exactBeam" valueReference="230" description="Integrate the beam&apos;s modes exactly over each step (false: Newmark&apos;s rule, as the masses)" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="solver.internalStep" valueReference="231" description="Internal step in use: solver.timeStep, or the automatic step when that is 0" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="bridge.deckBand" valueReference="232" description="Top of the EN 1990 A2.4.4.2.1 band of the deck acceleration, max(30 Hz, 1.5 f1, f3)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="bridge.maxDeckAcceleration" valueReference="233" description="Largest |deck acceleration| in the EN 1990 A2.4.4.2.1 band over the stations and the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[1]" valueReference="234" description="Largest |acceleration| in the EN 1990 band at x/L = 1/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[2]" valueReference="235" description="Largest |acceleration| in the EN 1990 band at x/L = 2/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[3]" valueReference="236" description="Largest |acceleration| in the EN 1990 band at x/L = 3/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[4]" valueReference="237" description="Largest |acceleration| in the EN 1990 band at x/L = 4/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[5]" valueReference="238" description="Largest |acceleration| in the EN 1990 band at x/L = 5/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[6]" valueReference="239" description="Largest |acceleration| in the EN 1990 band at x/L = 6/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[7]" valueReference="240" description="Largest |acceleration| in the EN 1990 band at x/L = 7/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[8]" valueReference="241" description="Largest |acceleration| in the EN 1990 band at x/L = 8/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[9]" valueReference="242" description="Largest |acceleration| in the EN 1990 band at x/L = 9/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[10]" valueReference="243" description="Largest |acceleration| in the EN 1990 band at x/L = 10/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[11]" valueReference="244" description="Largest |acceleration| in the EN 1990 band at x/L = 11/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[12]" valueReference="245" description="Largest |acceleration| in the EN 1990 band at x/L = 12/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[13]" valueReference="246" description="Largest |acceleration| in the EN 1990 band at x/L = 13/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[14]" valueReference="247" description="Largest |acceleration| in the EN 1990 band at x/L = 14/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[15]" valueReference="248" description="Largest |acceleration| in the EN 1990 band at x/L = 15/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[16]" valueReference="249" description="Largest |acceleration| in the EN 1990 band at x/L = 16/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[17]" valueReference="250" description="Largest |acceleration| in the EN 1990 band at x/L = 17/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[18]" valueReference="251" description="Largest |acceleration| in the EN 1990 band at x/L = 18/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="bridge.maxDeckAcceleration[19]" valueReference="252" description="Largest |acceleration| in the EN 1990 band at x/L = 19/20 over the crossing" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[1].comfortRms" valueReference="253" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[1].maxComfortRms" valueReference="254" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[2].comfortRms" valueReference="255" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[2].maxComfortRms" valueReference="256" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[3].comfortRms" valueReference="257" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[3].maxComfortRms" valueReference="258" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[4].comfortRms" valueReference="259" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[4].maxComfortRms" valueReference="260" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[5].comfortRms" valueReference="261" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[5].maxComfortRms" valueReference="262" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[6].comfortRms" valueReference="263" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[6].maxComfortRms" valueReference="264" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[7].comfortRms" valueReference="265" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[7].maxComfortRms" valueReference="266" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[8].comfortRms" valueReference="267" description="ISO 2631-1 W_k-weighted vertical acceleration, running r.m.s. (tau = 1 s) at the last internal step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vehicle[8].maxComfortRms" valueReference="268" description="Largest ISO 2631-1 W_k running r.m.s. over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="train.maxComfortRms" valueReference="269" description="Largest ISO 2631-1 W_k running r.m.s. of any mass over the crossing (MTVV)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ground.verticalDisplacementLeft" valueReference="270" description="Vertical displacement of the left tower (upward); the deck&apos;s end and the cable&apos;s follow it" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="ground.verticalDisplacementRight" valueReference="271" description="Vertical displacement of the right tower (upward); the deck&apos;s end and the cable&apos;s follow it" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="time" valueReference="272" description="Simulation time (the FMU&apos;s clock)" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="63" dependencies=""/>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="78" dependencies=""/>
    <Output valueReference="79" dependencies=""/>
    <Output valueReference="80" dependencies=""/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="84" dependencies=""/>
    <Output valueReference="85" dependencies=""/>
    <Output valueReference="86" dependencies=""/>
    <Output valueReference="87" dependencies=""/>
    <Output valueReference="88" dependencies=""/>
    <Output valueReference="89" dependencies=""/>
    <Output valueReference="90" dependencies=""/>
    <Output valueReference="91" dependencies=""/>
    <Output valueReference="92" dependencies=""/>
    <Output valueReference="93" dependencies=""/>
    <Output valueReference="94" dependencies=""/>
    <Output valueReference="95" dependencies=""/>
    <Output valueReference="96" dependencies=""/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="127" dependencies=""/>
    <Output valueReference="128" dependencies=""/>
    <Output valueReference="129" dependencies=""/>
    <Output valueReference="130" dependencies=""/>
    <Output valueReference="131" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="133" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="136" dependencies=""/>
    <Output valueReference="137" dependencies=""/>
    <Output valueReference="138" dependencies=""/>
    <Output valueReference="139" dependencies=""/>
    <Output valueReference="140" dependencies=""/>
    <Output valueReference="141" dependencies=""/>
    <Output valueReference="142" dependencies=""/>
    <Output valueReference="143" dependencies=""/>
    <Output valueReference="144" dependencies=""/>
    <Output valueReference="145" dependencies=""/>
    <Output valueReference="146" dependencies=""/>
    <Output valueReference="147" dependencies=""/>
    <Output valueReference="148" dependencies=""/>
    <Output valueReference="149" dependencies=""/>
    <Output valueReference="150" dependencies=""/>
    <Output valueReference="151" dependencies=""/>
    <Output valueReference="152" dependencies=""/>
    <Output valueReference="153" dependencies=""/>
    <Output valueReference="154" dependencies=""/>
    <Output valueReference="155" dependencies=""/>
    <Output valueReference="156" dependencies=""/>
    <Output valueReference="157" dependencies=""/>
    <Output valueReference="158" dependencies=""/>
    <Output valueReference="159" dependencies=""/>
    <Output valueReference="160" dependencies=""/>
    <Output valueReference="161" dependencies=""/>
    <Output valueReference="162" dependencies=""/>
    <Output valueReference="163" dependencies=""/>
    <Output valueReference="164" dependencies=""/>
    <Output valueReference="165" dependencies=""/>
    <Output valueReference="166" dependencies=""/>
    <Output valueReference="167" dependencies=""/>
    <Output valueReference="168" dependencies=""/>
    <Output valueReference="169" dependencies=""/>
    <Output valueReference="170" dependencies=""/>
    <Output valueReference="171" dependencies=""/>
    <Output valueReference="172" dependencies=""/>
    <Output valueReference="173" dependencies=""/>
    <Output valueReference="174" dependencies=""/>
    <Output valueReference="175" dependencies=""/>
    <Output valueReference="176" dependencies=""/>
    <Output valueReference="177" dependencies=""/>
    <Output valueReference="178" dependencies=""/>
    <Output valueReference="179" dependencies=""/>
    <Output valueReference="180" dependencies=""/>
    <Output valueReference="181" dependencies=""/>
    <Output valueReference="182" dependencies=""/>
    <Output valueReference="183" dependencies=""/>
    <Output valueReference="184" dependencies=""/>
    <Output valueReference="185" dependencies=""/>
    <Output valueReference="186" dependencies=""/>
    <Output valueReference="187" dependencies=""/>
    <Output valueReference="188" dependencies=""/>
    <Output valueReference="189" dependencies=""/>
    <Output valueReference="190" dependencies=""/>
    <Output valueReference="191" dependencies=""/>
    <Output valueReference="192" dependencies=""/>
    <Output valueReference="193" dependencies=""/>
    <Output valueReference="194" dependencies=""/>
    <Output valueReference="195" dependencies=""/>
    <Output valueReference="196" dependencies=""/>
    <Output valueReference="197" dependencies=""/>
    <Output valueReference="198" dependencies=""/>
    <Output valueReference="199" dependencies=""/>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="209" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="216" dependencies=""/>
    <Output valueReference="217" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <Output valueReference="219" dependencies=""/>
    <Output valueReference="220" dependencies=""/>
    <Output valueReference="221" dependencies=""/>
    <Output valueReference="222" dependencies=""/>
    <Output valueReference="223" dependencies=""/>
    <Output valueReference="224" dependencies=""/>
    <Output valueReference="225" dependencies=""/>
    <Output valueReference="226" dependencies=""/>
    <Output valueReference="227" dependencies=""/>
    <Output valueReference="228" dependencies=""/>
    <Output valueReference="229" dependencies=""/>
    <Output valueReference="233" dependencies=""/>
    <Output valueReference="234" dependencies=""/>
    <Output valueReference="235" dependencies=""/>
    <Output valueReference="236" dependencies=""/>
    <Output valueReference="237" dependencies=""/>
    <Output valueReference="238" dependencies=""/>
    <Output valueReference="239" dependencies=""/>
    <Output valueReference="240" dependencies=""/>
    <Output valueReference="241" dependencies=""/>
    <Output valueReference="242" dependencies=""/>
    <Output valueReference="243" dependencies=""/>
    <Output valueReference="244" dependencies=""/>
    <Output valueReference="245" dependencies=""/>
    <Output valueReference="246" dependencies=""/>
    <Output valueReference="247" dependencies=""/>
    <Output valueReference="248" dependencies=""/>
    <Output valueReference="249" dependencies=""/>
    <Output valueReference="250" dependencies=""/>
    <Output valueReference="251" dependencies=""/>
    <Output valueReference="252" dependencies=""/>
    <Output valueReference="253" dependencies=""/>
    <Output valueReference="254" dependencies=""/>
    <Output valueReference="255" dependencies=""/>
    <Output valueReference="256" dependencies=""/>
    <Output valueReference="257" dependencies=""/>
    <Output valueReference="258" dependencies=""/>
    <Output valueReference="259" dependencies=""/>
    <Output valueReference="260" dependencies=""/>
    <Output valueReference="261" dependencies=""/>
    <Output valueReference="262" dependencies=""/>
    <Output valueReference="263" dependencies=""/>
    <Output valueReference="264" dependencies=""/>
    <Output valueReference="265" dependencies=""/>
    <Output valueReference="266" dependencies=""/>
    <Output valueReference="267" dependencies=""/>
    <Output valueReference="268" dependencies=""/>
    <Output valueReference="269" dependencies=""/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="238"/>
    <InitialUnknown valueReference="239"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="244"/>
    <InitialUnknown valueReference="245"/>
    <InitialUnknown valueReference="246"/>
    <InitialUnknown valueReference="247"/>
    <InitialUnknown valueReference="248"/>
    <InitialUnknown valueReference="249"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="257"/>
    <InitialUnknown valueReference="258"/>
    <InitialUnknown valueReference="259"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="261"/>
    <InitialUnknown valueReference="262"/>
    <InitialUnknown valueReference="263"/>
    <InitialUnknown valueReference="264"/>
    <InitialUnknown valueReference="265"/>
    <InitialUnknown valueReference="266"/>
    <InitialUnknown valueReference="267"/>
    <InitialUnknown valueReference="268"/>
    <InitialUnknown valueReference="269"/>
  </ModelStructure>
</fmiModelDescription>
