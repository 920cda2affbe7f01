//! The HTML fragment of the FMU's documentation/index.html.

pub const HTML: &str = r#"
<h2>KiteController</h2>
<p>The hierarchical flight controller and the intra-cycle spooling controller of
Reed et al., <i>Hierarchical Control Design and Performance Assessment of an Ocean Kite in a
Turbulent Flow Environment</i>, section 4 (eq. 14-31). Inputs are plant outputs of the same
names; outputs <code>ctrl.aileron</code>, <code>ctrl.elevator</code>, <code>ctrl.rudder</code> (rad)
and <code>ctrl.winch_speed</code> (m/s, + = spool out) feed the plant.</p>

<h3>Frames</h3>
<p>Ground frame: origin at the winch, x downstream, z up. Body frame (that of the shared
<code>kite-vehicle</code> model): x aft, y starboard, z up; attitude inputs are the z-y-x Euler
angles, body to ground <code>R = Rz(yaw) Ry(pitch) Rx(roll)</code>. On the sphere of radius |x|:
<code>u_lambda</code> (local east, increasing azimuth), <code>u_phi</code> (local north, increasing
elevation), <code>u_r = u_lambda x u_phi</code> outward.</p>

<h3>Flight controller</h3>
<ol>
<li><b>Path following.</b> Lemniscate of Booth on the sphere,
<code>lambda = lambda0 + a sin(st)/(1 + (a/b)^2 cos^2 st)</code>,
<code>phi = phi0 + (a/b)^2 sin(st) cos(st)/(1 + (a/b)^2 cos^2 st)</code>, <code>st = 2 pi s</code>
for <code>path.mean_elevation &lt; 0</code>, else <code>2 pi (1 - s)</code>; <code>s</code> in [0, 1),
one lap per unit, flown towards increasing <code>s</code>. <code>s*</code> (eq. 16) minimises the angle
between the kite and <code>Gamma(s)</code>: Newton's iteration on the cosine of that angle started
at the previous <code>s*</code> and kept within &plusmn;0.01 of it (so that the kite keeps its branch
at the crossing), falling back to a golden-section search on that bracket and a sampled search over
<code>path.search_window</code>; global search at the start and whenever that angle exceeds
<code>path.relocate_angle</code>. <code>v_des = (1 - w) p_par + w p_perp</code>, <code>w =
min(alpha, alpha0)/alpha0</code> (eq. 14, 15, 17); its velocity angle (eq. 18) is
<code>path.gamma_des</code>.</li>
<li><b>Tangent roll.</b> <code>xi</code> of eq. 19 (&gt; 0: starboard wing away from the winch);
<code>xi_des = clamp(k_gamma wrap(gamma_des - gamma), xi_min, xi_max)</code>. With the lift pointing
outward, <code>xi &gt; 0</code> turns the kite to port, i.e. increases <code>gamma</code>: this fixes
the sign of eq. 20, which the paper writes for its own orientation of <code>xi</code>.</li>
<li><b>Desired moments.</b> Roll: <code>M_x = -(kp e + ki &int;e + kd de/dt)</code>,
<code>e = xi - xi_des</code>; its derivative is the paper's <code>de/dt = d xi/dt - d xi_des/dt</code>,
<code>d xi/dt</code> from the body rates (no differencing delay) and <code>d xi_des/dt</code> the backward
difference of the command through its own first-order filter (<code>command_rate_tau</code>), the
difference through the PID's filter (<code>tau</code>); see the study below;
<code>moment.roll.derivative_of_error = false</code> differentiates <code>xi</code> alone; yaw:
<code>M_z = kp beta + ki &int;beta + kd d beta/dt</code> (backward difference, filtered). Integrals by
conditional integration (frozen while the surface is saturated and the error would push it
further) and clamped to <code>i_limit</code>. No pitch demand: the spooling mode sets the elevator.</li>
<li><b>Control allocation</b> (eq. 21). <code>M = M_o + A delta</code> from the
<code>kite-vehicle</code> surface model (the <code>vehicle.*</code> parameters and table, the same as
the plant's by default) at the apparent flow <code>flow(CM) - v_kite</code> on every surface (angular
rate neglected, as in the paper); <code>M_o</code> with the elevator at its commanded value; the roll
and yaw rows are solved for aileron and rudder, each then clipped to its limit.</li>
</ol>

<h3>Spooling controller</h3>
<p>Reel-in windows <code>[sc - s_w, sc + s_w]</code> and <code>[0.5 + sc - s_w, 0.5 + sc + s_w]</code>
(eq. 29-30, <code>sc = spool.centre</code>), reel-out elsewhere, at <code>u_spool</code> =
<code>spool.speed_fraction</code> times the last lap's mean flow speed at the kite (eq. 24); until a
valid lap has been measured, times the flow speed at the kite at the current sample (a single first
sample would not do: fmpy's <code>simulate_ssp</code> hands the controller a zero flow at its first real
sample, which stopped the winch for the whole first lap, 135 s). After every
valid lap, <code>s_w</code> solves the net-zero constraint (eq. 28) with that lap's mean ds/dt in each
of the five regions:
<code>s_w = [sc/sd1 + 0.5/sd3 + (0.5 - sc)/sd5] / [1/sd1 + 2/sd2 + 2/sd3 + 2/sd4 + 1/sd5]</code>,
clipped to [<code>spool.width_min</code>, <code>spool.width_max</code>]. The winch command is
<code>&plusmn;u_spool + k_l (l_SP(s) - l_T)</code>, kept &ge; 0 while reeling out and &le; 0 while reeling in,
with the set-point <code>l_SP</code> of eq. 31 around <code>spool.mean_length</code> (until a lap has been
measured, with the kite's initial ds/dt along the path in every region). Elevator <code>spool.elevator_out</code> while reeling out
(high angle of attack), <code>spool.elevator_in</code> while reeling in.</p>
<p>Laps are counted at forward crossings of <code>s = 0</code> of the unwrapped <code>s*</code> (robust
to the wrap and to a kite drifting back over it). A lap feeds the statistics only if flown in full
with no relocation and no jump of <code>s*</code> above <code>path.max_jump</code>.</p>

<h3>Gains and communication step (study)</h3>
<p>The reference gains were tuned for a continuous-time model. The loop was flown with the three
FMUs at their defaults (constant 1.43 m/s, 125 m, seabed), 600 s, with
<code>cargo run --release -p kite-system --example fly -- H 600 [ctrl:NAME=VALUE]</code>
(numbers after the first lap):</p>
<table>
<tr><th>communication step h</th><th>result</th></tr>
<tr><td>0.1 s</td><td>fails: no lap</td></tr>
<tr><td>0.08, 0.07, 0.05, 0.02 s</td><td>20.77-20.84 kW, RMS path angle 1.74-1.75 deg</td></tr>
<tr><td><b>0.01 s (default)</b></td><td>20.85 kW, 1.74 deg</td></tr>
<tr><td>0.002 s</td><td>20.86 kW, 1.74 deg</td></tr>
</table>
<p>The roll derivative. The paper differentiates the error, so <code>-kd d xi_des/dt</code> feeds the
command's rate forward. Without it the tangent roll lags a moving command by <code>(c + kd)/kp</code>,
c the half-wings' own roll damping (about 0.8-1.4 MN m s at 7-9 m/s against
<code>kp = kd = 630,254</code>), i.e. 2.3-3.2 s, longer than the 1.2 s the kite takes through a lobe
end at 50 m; with it by <code>c/kp</code>. The derivative of <code>xi</code> alone gives 20.40 kW
(1.78 deg) here and loses the 50 m cases (msr-50 reaches the surface at t = 151 s;
<code>kitesim/README.md</code>, Table 2). Two filters make it work sampled:</p>
<ul>
<li><code>moment.roll.tau</code> = 50 ms (5 steps; the reference's 1 ms is a continuous-time filter).
<code>xi_des</code> follows the course angle, which the roll itself turns: the raw difference of the
sampled command closes a loop through the kite's turn rate that is unstable at 10 ms (with 1 ms and
no command filter: 2 laps and 6.5 kW in 600 s, no Table 2 case flies). Unfiltered, the measured-rate
loop is also at <code>kd h / Ixx</code> = 1 and flies only up to h = 25 ms; with 50 ms it flies up to
80 ms and with 2, 3, 4 times the reference <code>kd</code> (20.95, 21.04, 21.11 kW).</li>
<li><code>moment.roll.command_rate_tau</code> = 0.2 s on <code>d xi_des/dt</code> (pole at 5 rad/s,
above the path's rates, ~2.6 rad/s at a 50 m lobe end). Not needed for stability (0: 20.84 kW;
0.5 s: 20.86 kW), but it keeps the result of a master with a one-step delay on every connection
(libcosim's stepping) close: `defaults` over 600 s, libcosim against kitesim, -0.10 % (-0.20 %
after 300 s) with it, -0.45 % (-1.0 % after 300 s) with both filters at 50 ms.</li>
</ul>
<p>The results agree with 2 ms to 0.06 %. The default communication step stays 10 ms, that of the
plant.</p>
<p>Yaw: the allocation (eq. 21) cancels the kite's own static yaw moment (about 8e5 N m per rad of
side-slip at 8 m/s), so <code>moment.yaw.kp</code> is the whole directional stiffness. The reference
5,729.6 N m/rad lets the side-slip drift (laps of 104-110 s instead of 92 s, RMS path angle
2.59 deg, 17.0 kW); 4e5 and 8e5 drive the rudder to its limits (13.3 and 8.4 kW). The default is
2e5 N m/rad. <code>roll.k_gamma</code> = 0.4 or 0.6 tracks tighter (RMS 1.06 / 0.79 deg) for
slightly less power (20.2 / 19.7 kW); the reference 0.2 is kept. A reel-in elevator of 0.2 rad
instead of 23 deg gives negative net power (-1.2 kW); 0.5 rad makes the plant diverge. With this
plant the tension minima come a little after the lobe ends: over 900 s with
<code>spool.width_max</code> = 0.19, <code>spool.centre</code> = 0.22 / 0.25 / 0.28 / 0.31 gives
15.8 / 20.0 / 22.9 / 22.2 kW; the paper's 0.25 stays the default.</p>

<h3>Sampling and bad input</h3>
<p>The commands at a communication point depend directly on the inputs at that point (declared
output dependencies): a master that sets the inputs and reads the outputs gets them with no delay;
<code>fmi2DoStep</code> commits the sample and holds the commands over the step.
Non-finite inputs are rejected by the FMI layer (<code>fmi2Error</code>). Two kinds of input get
the safe command: aileron and rudder 0, the reel-out elevator, winch speed 0,
<code>status.safe_mode</code> true, and a warning in the log naming the input (once per entry):</p>
<ul>
<li>a kite more than 90 deg from the centre of the figure-8 (behind the winch): the memory of the
levels is reset and the path is searched globally once it is back;</li>
<li>input no kite can have, a tether length &le; 0 or a kite within 1 mm of the winch (for example
the zeros fmpy's <code>simulate_ssp</code> sets on every connection before the first step): the
sample is ignored, nothing of it enters the memory (lap detection, the s* search, integrators and
filters, the spooling statistics), so the next sample with real input is the one the controller
would have taken without it (a first sample if nothing came before; otherwise one step longer
after the last real sample).</li>
</ul>
<p>Commands are never NaN.</p>
"#;
