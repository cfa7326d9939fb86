<?xml version="1.0" encoding="UTF-8"?>
<!--
  Permissions of fusion (reads the measurements, publishes the poses and the status).
  make-pki.sh fills the validity in and signs it with the permissions CA
  into OUTDIR/permissions/fusion.p7s; the subject is the certificate's.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="fusion">
      <subject_name>CN=fusion,O=wns-gps</subject_name>
      <validity><not_before>@NOT_BEFORE@</not_before><not_after>@NOT_AFTER@</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>
          <topics>
            <topic>wns_nav_pose</topic>
            <topic>wns_fusion_status</topic>
          </topics>
          <partitions><partition>*</partition></partitions>
        </publish>
        <subscribe>
          <topics>
            <topic>wns_imu_batch</topic>
            <topic>wns_step_event</topic>
            <topic>wns_gnss_epoch</topic>
          </topics>
          <partitions><partition>*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
