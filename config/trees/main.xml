<?xml version="1.0" encoding="UTF-8"?>
<!-- The main player (source design, Fig. 5): a Selector over the ways of playing the ball, first
     that applies wins. The two Sequences get behind the ball, then shoot. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback name="Main">
      <!-- Not in the source design: a robot that makes no progress backs off and tries again. -->
      <Sequence name="Recover">
        <Stuck/>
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
      <!-- Not in the source design: with two opponents or more within 0.3 m of a ball in a
           corner or against a side wall the main keeps out of the heap, at the trained place
           between the ball and the own goal, ready for the ball that comes out (spinning into a
           heap holds the robot still, and the opponents arriving behind it pin it to the wall;
           against a single opponent it spins, below). -->
      <Sequence name="Stay out of a heap">
        <Fallback name="Corner or side wall">
          <BallInCornerQuadrant/>
          <BallAgainstSideWall/>
        </Fallback>
        <OpponentNearBall count="2" distance_m="0.30"/>
        <PositionAtOptimalPlace/>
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
