<!-- Test only: the probe of test/stack_object_search.test (built with the tests). -->
<library path="lib/libwildos_zero_copy_probe">
  <class name="wildos/ZeroCopyProbe" type="wildos_test::ZeroCopyProbe" base_class_type="nodelet::Nodelet">
    <description>Reports the address of every message it receives on the stage topics (zero-copy test).</description>
  </class>
</library>
