<?xml version="1.0" encoding="UTF-8"?>
<!-- The assistant (source design, Fig. 8): one node, ready to become the main. -->
<root BTCPP_format="4" main_tree_to_execute="Assistant">
  <BehaviorTree ID="Assistant">
    <PositionAtOptimalPlace name="Position at the optimal place"/>
  </BehaviorTree>
</root>
