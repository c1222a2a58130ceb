<?xml version="1.0" encoding="UTF-8"?>
<!-- The main player (source design, Fig. 5): a Selector over the ways of playing the ball, first
     that applies wins. The two Sequences get behind the ball, then shoot. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback name="Main">
      <!-- Not in the source design: a robot that makes no progress backs off and tries again,
           also from a spin at the ball that a scrum of opponents holds still (against a single
           opponent the spin keeps contesting the ball). -->
      <Sequence name="Recover">
        <Fallback name="Blocked">
          <Stuck/>
          <Sequence name="Spin held by a scrum">
            <OpponentNearBall count="2"/>
            <Stuck held_spins="true"/>
          </Sequence>
        </Fallback>
        <BackOff/>
      </Sequence>
      <Sequence name="Wait for Ball to leave Ally Goalie Area">
        <BallInAllyGoalArea/>
        <WaitForBallToLeaveAllyGoalieArea/>
      </Sequence>
      <!-- Not in the source design: our penalty kick, from a run-up at the side of the goal. -->
      <Sequence name="Penalty Kick">
        <PenaltyRestart/>
        <PenaltyShot/>
      </Sequence>
      <Sequence name="Attack">
        <Inverter><FreeBallRestart/></Inverter>
        <Inverter><BallInCornerQuadrant/></Inverter>
        <Inverter><BallAgainstSideWall/></Inverter>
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
      <!-- The design spins the ball out of a corner; a ball pinned against a side wall is played
           the same way. -->
      <Sequence name="Spin">
        <Fallback name="Corner or side wall">
          <BallInCornerQuadrant/>
          <BallAgainstSideWall/>
        </Fallback>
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
