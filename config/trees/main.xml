<?xml version="1.0" encoding="UTF-8"?>
<!-- The main player (source design, Fig. 5): a Selector over the ways of playing the ball, first
     that applies wins. The two Sequences get behind the ball, then shoot. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback name="Main">
      <Sequence name="Wait for Ball to leave Ally Goalie Area">
        <BallInAllyGoalArea/>
        <WaitForBallToLeaveAllyGoalieArea/>
      </Sequence>
      <Sequence name="Attack">
        <Inverter><FreeBallRestart/></Inverter>
        <Inverter><BallInCornerQuadrant/></Inverter>
        <Inverter><BallInDefence/></Inverter>
        <RRTToBallAimingEnemyGoal/>
        <PredictiveRRTToBall/>
        <AlignedWithBallAndGoal/>
        <ShootToGoal/>
      </Sequence>
      <Sequence name="Free Ball">
        <FreeBallRestart/>
        <FreeBallFoulFollowLine/>
      </Sequence>
      <Sequence name="Spin">
        <BallInCornerQuadrant/>
        <SpinPrincipal/>
      </Sequence>
      <Sequence name="Clear">
        <RRTToBallAimingFarFromAllyGoal/>
        <AlignedWithBallAndFarFromAllyGoal/>
        <ShootToFarFromAllyGoal/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
