<!-- Argument checks of online.launch and offline.launch, included before anything else. A bad value stops
     roslaunch while it parses, before any node starts (roslaunch exits 1), with the message
       RLException: Invalid <arg> tag: LAUNCH: bad arg NAME:=VALUE (what is allowed). ...
     (roslaunch then prints the failing check's XML). -->
<launch>
  <arg name="launch" doc="name of the including launch file, for the messages"/>
  <arg name="robots" doc="must be an integer >= 1"/>
  <arg name="sim" doc="must be bullet or kinematic"/>
  <arg name="algorithm" doc="must be one of algorithms"/>
  <arg name="algorithms" doc="the allowed algorithm values, comma-separated (an empty entry allows the empty value)"/>

  <arg name="robots_ok" value="$(eval True if str(arg('robots')).isdigit() and int(str(arg('robots'))) >= 1 else
    (x for x in ()).throw(ValueError('%s: bad arg robots:=%s (the number of robots: an integer, at least 1)' %
    (arg('launch'), arg('robots')))))"/>
  <arg name="sim_ok" value="$(eval True if str(arg('sim')) in ('bullet', 'kinematic') else
    (x for x in ()).throw(ValueError('%s: bad arg sim:=%s (one of: bullet, kinematic)' % (arg('launch'), arg('sim')))))"/>
  <arg name="algorithm_ok" value="$(eval True if str(arg('algorithm')) in str(arg('algorithms')).split(',') else
    (x for x in ()).throw(ValueError('%s: bad arg algorithm:=%s (one of: %s)' % (arg('launch'), arg('algorithm'),
    ', '.join(a or '(empty: the default)' for a in str(arg('algorithms')).split(','))))))"/>
</launch>
