<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.9 profile for holdwatch: everything stays on this host.
  * builtin transports off; shared memory + UDPv4 restricted to 127.0.0.1 (interfaceWhiteList);
  * discovery by unicast to 127.0.0.1 (metatraffic unicast locator + initial peer), no
    multicast locator anywhere (ports 0 = the domain's well-known ports).
  Use: FASTRTPS_DEFAULT_PROFILES_FILE=<this file> for third-party tools, or
  DdsOptions::profile_file (the test peer: its dds-profile option) for holdwatch. The participant is then
  created from PARTICIPANT_QOS_DEFAULT itself (a copy would drop this profile).
  The writer/reader profiles below document the per-topic QoS that DdsTransport sets in code:
  reliable (warnings, acks, cargo state, forecasts, diagnostics, truth, clock) and sensor data
  (IMU, pore pressure).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>holdwatch_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>holdwatch_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="holdwatch_loopback" is_default_profile="true">
      <rtps>
        <name>holdwatch</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>holdwatch_shm</transport_id>
          <transport_id>holdwatch_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="holdwatch_reliable_writer">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>10000</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time>
            <sec>0</sec>
            <nanosec>100000000</nanosec>
          </max_blocking_time>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <publishMode>
          <kind>ASYNCHRONOUS</kind>
        </publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="holdwatch_reliable_reader">
      <topic>
        <historyQos>
          <kind>KEEP_ALL</kind>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>10000</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>10000</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>
    <data_writer profile_name="holdwatch_sensor_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>10</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_writer>
    <data_reader profile_name="holdwatch_sensor_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>10</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
