<?xml version="1.0"?>
<!-- A body with one of each dynamic flight control component, for
     verification/jsbsim/record_fcs.py: the pilot's commands drive them while the flight
     stands still. Its aerodynamics read the surfaces the components position. -->
<fdm_config name="fcs test" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea>
    <wingspan unit="FT"> 30 </wingspan>
    <chord unit="FT"> 4 </chord>
    <location name="AERORP" unit="IN"> <x> 88 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 1000 </ixx>
    <iyy unit="SLUG*FT2"> 1500 </iyy>
    <izz unit="SLUG*FT2"> 2400 </izz>
    <emptywt unit="LBS"> 1000 </emptywt>
    <location name="CG" unit="IN"> <x> 100 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <ground_reactions>
    <contact type="BOGEY" name="SKID">
      <location unit="IN"> <x> 100 </x> <y> 0 </y> <z> -20 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 1000 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 100 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
  </ground_reactions>
  <flight_control name="test">
    <channel name="dynamics">
      <actuator name="fcs/elevator-actuator">
        <input>fcs/elevator-cmd-norm</input>
        <lag>20</lag>
        <rate_limit>2</rate_limit>
        <clipto> <min>-0.8</min> <max>0.8</max> </clipto>
        <output>fcs/elevator-pos-norm</output>
      </actuator>
      <actuator name="fcs/aileron-actuator">
        <input>fcs/aileron-cmd-norm</input>
        <rate_limit sense="incr">1.5</rate_limit>
        <rate_limit sense="decr">3</rate_limit>
        <bias>0.01</bias>
      </actuator>
      <kinematic name="fcs/flap-control">
        <input>fcs/flap-cmd-norm</input>
        <traverse>
          <setting> <position>0</position> <time>0</time> </setting>
          <setting> <position>10</position> <time>2</time> </setting>
          <setting> <position>30</position> <time>1</time> </setting>
        </traverse>
        <output>fcs/flap-pos-deg</output>
      </kinematic>
      <lag_filter name="fcs/rudder-lag">
        <input>fcs/rudder-cmd-norm</input>
        <c1>5</c1>
      </lag_filter>
      <washout_filter name="fcs/rudder-washout">
        <input>fcs/rudder-cmd-norm</input>
        <c1>2</c1>
      </washout_filter>
      <lead_lag_filter name="fcs/rudder-lead-lag">
        <input>fcs/rudder-cmd-norm</input>
        <c1>0.5</c1> <c2>2</c2> <c3>1</c3> <c4>8</c4>
      </lead_lag_filter>
      <second_order_filter name="fcs/rudder-second-order">
        <input>fcs/rudder-cmd-norm</input>
        <c1>0</c1> <c2>0</c2> <c3>25</c3> <c4>1</c4> <c5>6</c5> <c6>25</c6>
      </second_order_filter>
      <integrator name="fcs/trim-integrator">
        <input>fcs/pitch-trim-cmd-norm</input>
        <c1>0.5</c1>
      </integrator>
      <pid name="fcs/roll-pid">
        <input>fcs/aileron-actuator</input>
        <kp>0.5</kp> <ki>0.2</ki> <kd>0.01</kd>
      </pid>
      <sensor name="fcs/rudder-sensor">
        <input>fcs/rudder-cmd-norm</input>
        <lag>8</lag>
        <bias>0.02</bias>
      </sensor>
    </channel>
  </flight_control>
  <aerodynamics>
    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <value>0.2</value>
            <property>fcs/elevator-pos-norm</property>
            <property>fcs/flap-pos-deg</property>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>0.02</value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
