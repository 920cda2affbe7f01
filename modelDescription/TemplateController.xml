<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TemplateController" guid="{8adccb5f-a692-cec2-f7d0-63e52085866d}" description="Template controller of the ocean kite: path following, tangent-roll and side-slip control, switched reel-out / reel-in spooling" author="ocean-kite FMU developers" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TemplateController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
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
    <ScalarVariable name="track.distance" valueReference="5" description="distance from the path beyond which the desired direction points straight at it (13.1 m: the stock controller&apos;s 6 deg at 125 m)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="13.1"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="roll.k_course" valueReference="6" description="tangent-roll set-point per rad of course error" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.4"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="roll.xi_max" valueReference="7" description="largest tangent-roll set-point, either way" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="roll.kp" valueReference="8" description="aileron per rad of tangent-roll error at roll.ref_speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="3.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="roll.kd" valueReference="9" description="aileron per rad/s of tangent-roll rate at roll.ref_speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="1.5"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="yaw.k_beta" valueReference="10" description="rudder per rad of side-slip at roll.ref_speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.58"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="roll.ref_speed" valueReference="11" description="kite speed at which the surface gains hold as given" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="7.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="surface_limit" valueReference="12" description="largest deflection commanded, every surface (the reference kite&apos;s limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="spool.speed_fraction" valueReference="13" description="winch speed / flow speed at the kite, reeling out or in (1/3: the classic optimum of reel-out)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.3333333333333333"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="spool.window" valueReference="14" description="half-width in s of the reel-in window around each lobe end (s = 0.25, 0.75) in the first lap" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.125"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="spool.window_gain" valueReference="15" description="change of the window at the end of a lap per metre of tether length above spool.mean_length, 1/m" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.002"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="spool.length_gain" valueReference="16" description="winch speed per metre of tether length away from spool.mean_length, 1/s" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.02"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="spool.elevator_out" valueReference="17" description="elevator while reeling out (high angle of attack)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="spool.elevator_in" valueReference="18" description="elevator while reeling in (nose down: low angle of attack, low tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" start="0.4014257279586958"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="kite.x" valueReference="19" description="kite centre of mass, ground frame (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="119.41706114070075"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="kite.y" valueReference="20" description="kite centre of mass, ground frame (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="kite.z" valueReference="21" description="kite centre of mass, ground frame (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="36.940025832667445"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="kite.vx" valueReference="22" description="velocity of the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="kite.vy" valueReference="23" description="velocity of the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="kite.vz" valueReference="24" description="velocity of the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="kite.roll" valueReference="25" description="roll angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="kite.pitch" valueReference="26" description="pitch angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="kite.yaw" valueReference="27" description="yaw angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="kite.p" valueReference="28" description="body angular rate about body x (aft), y (starboard), z (up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="kite.q" valueReference="29" description="body angular rate about body x (aft), y (starboard), z (up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="kite.r" valueReference="30" description="body angular rate about body x (aft), y (starboard), z (up)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="kite.beta" valueReference="31" description="side-slip at the centre of mass, asin(v_app,y / |v_app|), positive for flow from port" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="kite.flow_u" valueReference="32" description="flow velocity at the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="kite.flow_v" valueReference="33" description="flow velocity at the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="kite.flow_w" valueReference="34" description="flow velocity at the centre of mass, ground frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="tether.length" valueReference="35" description="unspooled tether length" causality="input" variability="continuous">
      <Real unit="m" start="125.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="kite.flow_speed" valueReference="36" description="flow speed at the centre of mass" causality="input" variability="continuous">
      <Real unit="m/s" start="1.43"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="ctrl.aileron" valueReference="37" description="aileron deflection; &gt; 0: starboard half-wing +delta, port -delta (rolls the starboard wing up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="ctrl.elevator" valueReference="38" description="elevator deflection; &gt; 0: more tail lift, nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="ctrl.rudder" valueReference="39" description="rudder deflection; &gt; 0: fin lift to starboard, nose to port" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="ctrl.winch_speed" valueReference="40" description="commanded winch speed, positive = spool out" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="path.s" valueReference="41" description="path variable s* of the closest path point, in [0, 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="path.lap" valueReference="42" description="laps completed (forward crossings of s = 0)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="path.angle_error" valueReference="43" description="angle between the kite and the closest path point, seen from the winch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="roll.xi" valueReference="44" description="tangent roll angle, &gt; 0: starboard wing away from the winch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="roll.xi_des" valueReference="45" description="tangent roll set-point" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="spool.mode" valueReference="46" description="+1 reeling out, -1 reeling in, 0 holding (no path to follow)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="39" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="40" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="41" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="42" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="43" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="44" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="45" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="46" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="47" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
