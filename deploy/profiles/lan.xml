<?xml version="1.0" encoding="UTF-8" ?>
<!-- Participant profile "lan": the companion board and the ground PC on one
     IP network (Wi-Fi). UDPv4 only, on this host's address alone
     ($PASILLO_DDS_INTERFACE: the interface allow-list and every locator),
     unicast discovery through the initial peers ($PASILLO_DDS_PEERS: both
     hosts' addresses), no multicast, no shared memory, and a 1 s participant
     lease announced every 0.2 s, so a crashed owner of rt/yaw_cmd is replaced
     by the standby navigator in about a second. The addresses are not written
     here: each host's environment file gives them (deploy/companion/pasillo.env,
     deploy/ground/pasillo.env; docs/DEPLOYMENT.md). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>pasillo_udp_lan</transport_id>
        <type>UDPv4</type>
        <!-- replaced by $PASILLO_DDS_INTERFACE; loopback until then -->
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lan">
      <rtps>
        <name>pasillo</name>
        <propertiesPolicy>
          <properties>
            <property>
              <name>pasillo.requires</name>
              <value>PASILLO_DDS_INTERFACE,PASILLO_DDS_PEERS</value>
            </property>
          </properties>
        </propertiesPolicy>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>pasillo_udp_lan</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>1</sec>
              <nanosec>0</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>200000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
