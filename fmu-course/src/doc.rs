//! The HTML fragment of the FMU's documentation/index.html.

pub const HTML: &str = r#"
<h2>CourseController</h2>
<p>A course-angle tracking flight controller for the ocean kite, in the style of the
airborne-wind-energy literature, with the intra-cycle spooling controller of Reed et al. (section
4.2). The design, equations and references: the crate's README.md (fmu-course).</p>
<ol>
<li><b>Guidance.</b> Closest path point <code>s*</code> (the stock search); the path's course
<code>gamma_p</code>, signed cross-track distance <code>d</code> (m, &gt; 0: path to the left) and
geodesic curvature <code>kappa</code>; line of sight <code>gamma_ref = gamma_p + atan(d /
guidance.lookahead)</code>.</li>
<li><b>Turn law.</b> <code>kappa_des = kappa + wrap(gamma_ref - gamma) / guidance.turn_length</code>,
limited to <code>1/guidance.min_turn_radius</code>, <code>a_des = v_t^2 kappa_des</code>, <code>xi_des = asin(m a_des / L)</code> (L: the lift from the
surface model at the current apparent flow), limited to <code>guidance.xi_max</code>.</li>
<li><b>Roll and yaw</b>, gains at <code>schedule.reference_speed</code> scaled by
<code>q/q_ref</code> (angles) and <code>v/v_ref</code> (rates):
<code>M_x = -(roll.kp Sq e + roll.kd Sv de/dt)</code>, <code>e = xi - xi_des</code>;
<code>M_z = yaw.kp Sq beta + yaw.kd Sv (a_des/v_t - omega.u_r)</code>.</li>
<li><b>Allocation</b> and <b>spooling</b>: the stock controller's (paper eq. 21 and 22-31).</li>
</ol>
"#;
