<library path="lib/libwildos_scoring_nodelet">
  <class name="wildos_scoring/ScoringNodelet" type="wildos_scoring::ScoringNodelet"
         base_class_type="nodelet::Nodelet">
    <description>WildOS stage 4: scores the navigation graph's frontier nodes in N_bins goal
      headings from the vision maps (Algorithm 8) and publishes the scored graph.</description>
  </class>
</library>
