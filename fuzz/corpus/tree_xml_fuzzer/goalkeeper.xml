<?xml version="1.0" encoding="UTF-8"?>
<!-- The goalkeeper (source design, Fig. 4): a Sequence whose first items take priority. Each item
     is "skip unless its condition holds, else act": a Fallback of the conditions that let it pass
     (SUCCESS) and the action, which returns RUNNING while it acts. Parameters not given here come
     from config/strategy.json ("nodes"). -->
<root BTCPP_format="4" main_tree_to_execute="Goalkeeper">
  <BehaviorTree ID="Goalkeeper">
    <Sequence name="Goalkeeper">
      <!-- Not in the source design: a keeper that makes no progress backs off and tries again. -->
      <Fallback name="Recover">
        <Inverter><Stuck/></Inverter>
        <BackOff/>
      </Fallback>
      <Fallback name="Get Back to Goal">
        <RobotInGoal/>
        <GetBackToGoal/>
      </Fallback>
      <!-- Not in the source design: a ball in the own goal area must be out of it within 3 s
           (docs/vsss-rules.md), whoever stands near it; only a ball coming fast at the goal is
           caught first. -->
      <Fallback name="Goal Clear">
        <Inverter><BallInAllyGoalArea/></Inverter>
        <Sequence name="Fast at the goal">
          <BallFast/>
          <BallTowardOwnGoal/>
        </Sequence>
        <GoalClear/>
      </Fallback>
      <!-- Ball far: centred, unless it comes fast at the goal (then Goal Predict). -->
      <Fallback name="Goal Center">
        <Inverter><BallFar/></Inverter>
        <Sequence name="Fast at the goal">
          <BallFast/>
          <BallTowardOwnGoal/>
        </Sequence>
        <GoalCenter/>
      </Fallback>
      <Fallback name="Goal Predict">
        <Inverter><BallFast/></Inverter>
        <Inverter><BallTowardOwnGoal/></Inverter>
        <GoalPredict/>
      </Fallback>
      <!-- Spin near the ball, unless an opponent is near it too; but never hold the ball in the
           own goal area. -->
      <Fallback name="Goal Spin">
        <Inverter><BallNearRobot/></Inverter>
        <Sequence name="Opponent near, outside the area">
          <OpponentNearBall/>
          <Inverter><BallInAllyGoalArea/></Inverter>
        </Sequence>
        <GoalSpin/>
      </Fallback>
      <GoalCatch name="Goal Catch"/>
    </Sequence>
  </BehaviorTree>
</root>
