<?xml version="1.0" encoding="UTF-8"?>
<!-- The assistant (source design, Fig. 8): one node, ready to become the main; and, not in the
     design, the recovery of a robot that makes no progress (it backs off, then tries again). -->
<root BTCPP_format="4" main_tree_to_execute="Assistant">
  <BehaviorTree ID="Assistant">
    <Fallback name="Assistant">
      <Sequence name="Recover">
        <Stuck/>
        <BackOff/>
      </Sequence>
      <PositionAtOptimalPlace name="Position at the optimal place"/>
    </Fallback>
  </BehaviorTree>
</root>
