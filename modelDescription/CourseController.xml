<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CourseController" guid="{6faff271-1a7e-2338-c045-695d13cdd7dd}" description="Course-angle tracking flight controller of the ocean kite (line-of-sight guidance, curvature-demand turn law, roll and yaw loops scheduled on dynamic pressure, linearised allocation) with the paper&apos;s intra-cycle spooling" author="ocean-kite FMU developers" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CourseController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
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
  <DefaultExperiment startTime="0.0" stopTime="600.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="path.a" valueReference="0" description="Lemniscate of Booth: a_booth (half-width in azimuth, rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="path.b" valueReference="1" description="Lemniscate of Booth: b_booth ((a/b)^2 sets the height)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.6"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="path.mean_elevation" valueReference="2" description="elevation of the figure-8&apos;s centre (&lt; 0 below a surface platform; the sign also sets the direction of travel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.3"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="path.mean_azimuth" valueReference="3" description="azimuth of the figure-8&apos;s centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="spool.mean_length" valueReference="4" description="l_T,0: mean tether length set-point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="125.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="path.search_window" valueReference="5" description="width in s of the local search for s* around the previous s*" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="path.relocate_angle" valueReference="6" description="angle from the path above which a global search relocates s*" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.17453292519943295"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="path.max_jump" valueReference="7" description="largest change of s* between two samples counted as flight along the path (larger: the lap&apos;s statistics are not used by the spooling)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.05"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="guidance.lookahead" valueReference="8" description="Delta of the line-of-sight law: cross-track distance at which the course reference is 45 deg off the path&apos;s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="8.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="guidance.turn_length" valueReference="9" description="l_chi: distance of flight over which a course error is turned out" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="10.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="guidance.min_turn_radius" valueReference="10" description="r_min: radius of the tightest turn asked for (the curvature demand is limited to 1/r_min)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="4.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="guidance.xi_max" valueReference="11" description="largest |xi_des|, the tangent roll of the tightest turn asked for" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="schedule.reference_speed" valueReference="12" description="apparent speed at the kite at which the gains have their nominal values" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="5.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="schedule.min_speed" valueReference="13" description="lowest apparent speed the gains are scheduled for (below: held)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="2.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="schedule.max_speed" valueReference="14" description="highest apparent speed the gains are scheduled for (above: held)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="15.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="roll.kp" valueReference="15" description="kp_xi: roll moment per rad of tangent-roll error at the reference speed (times q/q_ref)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="1000000.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="roll.kd" valueReference="16" description="kd_xi: roll moment per rad/s of tangent-roll error rate at the reference speed, N m s (times v/v_ref)" causality="parameter" variability="tunable" initial="exact">
      <Real start="300000.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="roll.tau" valueReference="17" description="time constant of the filter on the roll derivative" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.05"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="roll.command_rate_tau" valueReference="18" description="time constant of the filter on d xi_des/dt" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.2"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="yaw.kp" valueReference="19" description="kp_beta: yaw moment per rad of side-slip at the reference speed (times q/q_ref)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="100000.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="yaw.kd" valueReference="20" description="kd_r: yaw moment per rad/s of turn-rate error at the reference speed, N m s (times v/v_ref)" causality="parameter" variability="tunable" initial="exact">
      <Real start="400000.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="spool.enabled" valueReference="21" description="intra-cycle spooling on (off: winch speed 0, reel-out elevator)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="spool.centre" valueReference="22" description="sc: centre of the first reel-in window in s (the second is at 0.5 + sc); 0 &lt; sc &lt; 0.5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="spool.initial_width" valueReference="23" description="s_w of the first laps, before a valid lap has been measured" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.125"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="spool.width_min" valueReference="24" description="lower clip of the solved s_w" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="spool.width_max" valueReference="25" description="upper clip of the solved s_w (at most min(sc, 0.5 - sc))" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.25"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="spool.speed_fraction" valueReference="26" description="u_spool / lap-mean flow speed at the kite (paper eq. 24: one third)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.3333333333333333"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="spool.length_gain" valueReference="27" description="k_l: winch speed per metre of tether-length error, 1/s" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.1"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="spool.elevator_in" valueReference="28" description="elevator while reeling in (low angle of attack)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.4014257279586958"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="spool.elevator_out" valueReference="29" description="elevator while reeling out (high angle of attack)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="alloc.min_speed" valueReference="30" description="apparent speed below which the surfaces are left neutral (no authority)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0.1"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="vehicle.mass" valueReference="31" description="kite mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="945.35"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="vehicle.fluid_density" valueReference="32" description="water density (kite, buoyancy and tether)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1000.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="vehicle.portWing.ac_x" valueReference="33" description="portWing aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.44372"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="vehicle.portWing.ac_y" valueReference="34" description="portWing aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-2.5"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="vehicle.portWing.ac_z" valueReference="35" description="portWing aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0873"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="vehicle.portWing.roll" valueReference="36" description="portWing surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-0.03490658503988659"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="vehicle.portWing.area" valueReference="37" description="portWing reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="vehicle.stbdWing.ac_x" valueReference="38" description="stbdWing aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.44372"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="vehicle.stbdWing.ac_y" valueReference="39" description="stbdWing aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.5"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="vehicle.stbdWing.ac_z" valueReference="40" description="stbdWing aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0873"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="vehicle.stbdWing.roll" valueReference="41" description="stbdWing surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.03490658503988659"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="vehicle.stbdWing.area" valueReference="42" description="stbdWing reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="vehicle.hStab.ac_x" valueReference="43" description="hStab aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="6.125"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="vehicle.hStab.ac_y" valueReference="44" description="hStab aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="vehicle.hStab.ac_z" valueReference="45" description="hStab aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="vehicle.hStab.roll" valueReference="46" description="hStab surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="vehicle.hStab.area" valueReference="47" description="hStab reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="vehicle.vStab.ac_x" valueReference="48" description="vStab aerodynamic centre, body x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="6.40295"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="vehicle.vStab.ac_y" valueReference="49" description="vStab aerodynamic centre, body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="vehicle.vStab.ac_z" valueReference="50" description="vStab aerodynamic centre, body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="vehicle.vStab.roll" valueReference="51" description="vStab surface frame rotation about body x (dihedral; -pi/2 for the fin)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="vehicle.vStab.area" valueReference="52" description="vStab reference area of its coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="10.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="vehicle.aileron.limit" valueReference="53" description="aileron deflection limit (symmetric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="vehicle.aileron.dCL_a2" valueReference="54" description="aileron lift increment a2 of a2*d^2 + a1*d, d in degrees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-6.4e-8"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="vehicle.aileron.dCL_a1" valueReference="55" description="aileron lift increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.018974"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="vehicle.aileron.dCD_a2" valueReference="56" description="aileron drag increment a2 (per degree^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="4.84e-5"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="vehicle.aileron.dCD_a1" valueReference="57" description="aileron drag increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00035"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="vehicle.elevator.limit" valueReference="58" description="elevator deflection limit (symmetric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="vehicle.elevator.dCL_a2" valueReference="59" description="elevator lift increment a2 of a2*d^2 + a1*d, d in degrees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="6.6e-9"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="vehicle.elevator.dCL_a1" valueReference="60" description="elevator lift increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0084464"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="vehicle.elevator.dCD_a2" valueReference="61" description="elevator drag increment a2 (per degree^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.758e-5"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="vehicle.elevator.dCD_a1" valueReference="62" description="elevator drag increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0007757"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="vehicle.rudder.limit" valueReference="63" description="rudder deflection limit (symmetric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="vehicle.rudder.dCL_a2" valueReference="64" description="rudder lift increment a2 of a2*d^2 + a1*d, d in degrees" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="vehicle.rudder.dCL_a1" valueReference="65" description="rudder lift increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0038157"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="vehicle.rudder.dCD_a2" valueReference="66" description="rudder drag increment a2 (per degree^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.178e-5"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="vehicle.rudder.dCD_a1" valueReference="67" description="rudder drag increment a1 (per degree)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="vehicle.surface_file" valueReference="68" description="lift/drag table of the four surfaces (CSV, format of data/kite/surfaces_avl.csv): a file name in the FMU&apos;s resources, or a path" causality="parameter" variability="fixed" initial="exact">
      <String start="surfaces_avl.csv"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="vehicle.dynamic_pressure" valueReference="69" description="flow whose dynamic pressure loads a surface: `crossflow` (the flow normal to its span; the tables are for zero side-slip) or `total` (the whole apparent flow, the reference code&apos;s form)" causality="parameter" variability="fixed" initial="exact">
      <String start="crossflow"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="kite.x" valueReference="70" description="kite centre of mass, ground frame (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="119.41706114070075"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="kite.y" valueReference="71" description="kite centre of mass, ground frame (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="kite.z" valueReference="72" description="kite centre of mass, ground frame (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="36.940025832667445"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="kite.vx" valueReference="73" description="velocity of the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="kite.vy" valueReference="74" description="velocity of the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="kite.vz" valueReference="75" description="velocity of the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="kite.roll" valueReference="76" description="roll angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="kite.pitch" valueReference="77" description="pitch angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="kite.yaw" valueReference="78" description="yaw angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="kite.p" valueReference="79" description="body angular rate about body x (aft), y (starboard), z (up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="kite.q" valueReference="80" description="body angular rate about body x (aft), y (starboard), z (up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="kite.r" valueReference="81" description="body angular rate about body x (aft), y (starboard), z (up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="kite.beta" valueReference="82" description="side-slip at the centre of mass, asin(v_app,y / |v_app|), positive for flow from port" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="tether.length" valueReference="83" description="unspooled tether length" causality="input" variability="continuous">
      <Real unit="m" start="125.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="kite.flow_u" valueReference="84" description="flow velocity at the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="kite.flow_v" valueReference="85" description="flow velocity at the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="kite.flow_w" valueReference="86" description="flow velocity at the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="ctrl.aileron" valueReference="87" description="aileron deflection; &gt; 0: starboard half-wing +delta, port -delta (rolls the starboard wing up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="ctrl.elevator" valueReference="88" description="elevator deflection; &gt; 0: more tail lift, nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="ctrl.rudder" valueReference="89" description="rudder deflection; &gt; 0: fin lift to starboard, nose to port" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="ctrl.winch_speed" valueReference="90" description="commanded winch speed, positive = spool out" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="path.s" valueReference="91" description="path variable s* of the closest path point, in [0, 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="path.lap" valueReference="92" description="laps completed (forward crossings of s = 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="path.angle_error" valueReference="93" description="angle between the kite and Gamma(s*) seen from the winch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="path.cross_track" valueReference="94" description="signed cross-track distance to the path, &gt; 0: the path lies to the left (seen from outside)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="path.curvature" valueReference="95" description="geodesic curvature of the path at s*, &gt; 0: turning left" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="course.gamma" valueReference="96" description="course (velocity angle) of the kite, from local east towards local north" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="course.gamma_ref" valueReference="97" description="course reference of the line-of-sight law" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="course.accel_des" valueReference="98" description="lateral acceleration the turn law asks for, &gt; 0: to the left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="course.lift" valueReference="99" description="hydrodynamic force normal to the apparent flow (the turn law&apos;s lift)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="roll.xi" valueReference="100" description="tangent roll angle, &gt; 0: starboard wing away from the winch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="roll.xi_des" valueReference="101" description="desired tangent roll of the turn law" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="moment.roll_des" valueReference="102" description="desired hydrodynamic moment about body x (aft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="moment.yaw_des" valueReference="103" description="desired hydrodynamic moment about body z (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="schedule.dynamic_pressure" valueReference="104" description="dynamic pressure of the apparent flow at the kite, the schedule&apos;s variable" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="spool.width" valueReference="105" description="s_w: half-width in s of the reel-in windows of the lap in progress (paper eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="spool.speed" valueReference="106" description="u_spool: nominal spool speed of the lap in progress" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="spool.length_setpoint" valueReference="107" description="tether-length set-point l_T,SP(s) (paper eq. 31)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="spool.mode" valueReference="108" description="+1 reeling out, -1 reeling in, 0 spooling off or safe mode" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="alloc.solved" valueReference="109" description="the allocation had flow enough to solve for aileron and rudder (false: both neutral)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="alloc.saturated" valueReference="110" description="bit mask of clipped deflections: 1 aileron, 2 elevator, 4 rudder" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="status.safe_mode" valueReference="111" description="safe command (neutral surfaces, reel-out elevator, winch held): kite more than 90 deg from the figure-8&apos;s centre, or tether.length &lt;= 0 or kite at the winch (input ignored)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="88" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="89" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="90" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="91" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="92" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="93" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="94" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="95" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="96" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="97" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="98" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="99" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="100" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="101" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="102" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="103" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="104" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="105" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="106" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="107" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="108" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="109" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="110" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="111" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
      <Unknown index="112" dependencies="71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
