<?xml version="1.0" encoding="UTF-8"?>
<!-- The goalkeeper (source design, Fig. 4): a Sequence whose first items take priority. Each item
     is "skip unless its condition holds, else act": a Fallback of the conditions that let it pass
     (SUCCESS) and the action, which returns RUNNING while it acts. Parameters not given here come
     from config/strategy.json ("nodes"). -->
<root BTCPP_format="4" main_tree_to_execute="Goalkeeper">
  <BehaviorTree ID="Goalkeeper">
    <Sequence name="Goalkeeper">
      <Fallback name="Get Back to Goal">
        <RobotInGoal/>
        <GetBackToGoal/>
      </Fallback>
      <Fallback name="Goal Center">
        <BallFast/>
        <Inverter><BallFar/></Inverter>
        <GoalCenter/>
      </Fallback>
      <Fallback name="Goal Predict">
        <Inverter><BallFast/></Inverter>
        <Inverter><BallTowardOwnGoal/></Inverter>
        <GoalPredict/>
      </Fallback>
      <Fallback name="Goal Spin">
        <Inverter><BallNearRobot/></Inverter>
        <OpponentNearBall/>
        <GoalSpin/>
      </Fallback>
      <GoalCatch name="Goal Catch"/>
    </Sequence>
  </BehaviorTree>
</root>
