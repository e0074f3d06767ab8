<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>ActionValueCard</name>
    <message>
        <source>State %1</source>
        <translation>Zustand %1</translation>
    </message>
</context>
<context>
    <name>ActionValueSnapshot</name>
    <message>
        <source>linear Q&apos;s weights: Q(o, a) is the sum over the features of w(f, a) times the feature&apos;s value at the observation o (1 at its centre, falling off a spacing away)</source>
        <translation>die Gewichte von linear Q: Q(o, a) ist die Summe über die Merkmale von w(f, a) mal dem Wert des Merkmals bei der Beobachtung o (1 in seinem Zentrum, abfallend über einen Abstand)</translation>
    </message>
</context>
<context>
    <name>MazeEdits</name>
    <message>
        <source>Delete %1</source>
        <translation>%1 löschen</translation>
    </message>
    <message>
        <source>Move %1</source>
        <translation>%1 verschieben</translation>
    </message>
    <message>
        <source>Edit %1 %2</source>
        <translation>%1 %2 bearbeiten</translation>
    </message>
    <message>
        <source>Set start pose</source>
        <translation>Startpose festlegen</translation>
    </message>
    <message>
        <source>Set exit region</source>
        <translation>Ausgangsbereich festlegen</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message numerus="yes">
        <source>%n items</source>
        <translation>
            <numerusform>%n Element</numerusform>
            <numerusform>%n Elemente</numerusform>
        </translation>
    </message>
    <message>
        <source>wall</source>
        <translation>Wand</translation>
    </message>
    <message numerus="yes">
        <source>%n walls</source>
        <translation>
            <numerusform>%n Wand</numerusform>
            <numerusform>%n Wände</numerusform>
        </translation>
    </message>
    <message>
        <source>box</source>
        <translation>Kiste</translation>
    </message>
    <message numerus="yes">
        <source>%n boxes</source>
        <translation>
            <numerusform>%n Kiste</numerusform>
            <numerusform>%n Kisten</numerusform>
        </translation>
    </message>
    <message>
        <source>cone</source>
        <translation>Kegel</translation>
    </message>
    <message numerus="yes">
        <source>%n cones</source>
        <translation>
            <numerusform>%n Kegel</numerusform>
            <numerusform>%n Kegel</numerusform>
        </translation>
    </message>
    <message>
        <source>start pose</source>
        <translation>Startpose</translation>
    </message>
    <message>
        <source>exit region</source>
        <translation>Ausgangsbereich</translation>
    </message>
    <message>
        <source>wall %1</source>
        <translation>Wand %1</translation>
    </message>
    <message>
        <source>box %1</source>
        <translation>Kiste %1</translation>
    </message>
    <message>
        <source>cone %1</source>
        <translation>Kegel %1</translation>
    </message>
</context>
<context>
    <name>MazeProblems</name>
    <message>
        <source>the wall has zero length (from and to coincide)</source>
        <translation>die Wand hat die Länge null (Anfang und Ende fallen zusammen)</translation>
    </message>
    <message>
        <source>box sizes must be positive</source>
        <translation>Kistengrößen müssen positiv sein</translation>
    </message>
    <message>
        <source>the cone radius must be positive</source>
        <translation>der Kegelradius muss positiv sein</translation>
    </message>
    <message>
        <source>the exit region is empty: max must exceed min in x and in y</source>
        <translation>der Ausgangsbereich ist leer: max muss in x und in y größer als min sein</translation>
    </message>
    <message>
        <source>the start is inside the exit region: every episode ends at once</source>
        <translation>der Start liegt im Ausgangsbereich: jede Episode endet sofort</translation>
    </message>
    <message>
        <source>the maze is too large to check whether the exit can be reached</source>
        <translation>das Labyrinth ist zu groß, um zu prüfen, ob der Ausgang erreichbar ist</translation>
    </message>
    <message>
        <source>the exit cannot be reached from the start by the robot&apos;s 279 mm wide body</source>
        <translation>der Ausgang ist vom Start aus mit dem 279 mm breiten Körper des Roboters nicht erreichbar</translation>
    </message>
    <message>
        <source>the robot (330 x 279 mm) at the start overlaps the obstacle %1</source>
        <translation>der Roboter (330 × 279 mm) überlappt am Start das Hindernis %1</translation>
    </message>
    <message>
        <source>the passage between %1 and %2 at (%3, %4) mm is %5 mm wide, under %6 mm (robot %7 mm + 2 x %8 mm protection) and on the only way to the exit: the robot backs up there instead of passing</source>
        <translation>der Durchgang zwischen %1 und %2 bei (%3, %4) mm ist %5 mm breit, unter %6 mm (Roboter %7 mm + 2 × %8 mm Schutzabstand), und liegt auf dem einzigen Weg zum Ausgang: Der Roboter setzt dort zurück, statt durchzufahren</translation>
    </message>
    <message>
        <source>%1 more passages are narrower than %2 mm</source>
        <translation>%1 weitere Durchgänge sind schmaler als %2 mm</translation>
    </message>
</context>
<context>
    <name>Parameters</name>
    <message>
        <source>learning</source>
        <translation>Lernen</translation>
    </message>
    <message>
        <source>states and rewards</source>
        <translation>Zustände und Belohnungen</translation>
    </message>
    <message>
        <source>actions</source>
        <translation>Aktionen</translation>
    </message>
    <message>
        <source>sensing and physics</source>
        <translation>Sensorik und Physik</translation>
    </message>
    <message>
        <source>episodes</source>
        <translation>Episoden</translation>
    </message>
    <message>
        <source>Learning rate η</source>
        <translation>Lernrate η</translation>
    </message>
    <message>
        <source>Learning rate eta in Q &lt;- (1-eta) Q + eta (r + beta max Q&apos;). The paper requires 0 &lt; eta &lt;= 1 and gives no value.</source>
        <translation>Lernrate eta in Q &lt;- (1-eta) Q + eta (r + beta max Q&apos;). Das Paper verlangt 0 &lt; eta &lt;= 1 und nennt keinen Wert.</translation>
    </message>
    <message>
        <source>Discount β</source>
        <translation>Diskontfaktor β</translation>
    </message>
    <message>
        <source>Discount factor beta. The paper requires 0 &lt; beta &lt;= 1 and gives no value; a large beta lets turning in place collect reward forever.</source>
        <translation>Diskontfaktor beta. Das Paper verlangt 0 &lt; beta &lt;= 1 und nennt keinen Wert; bei großem beta kann Drehen auf der Stelle endlos Belohnung sammeln.</translation>
    </message>
    <message>
        <source>Initial temperature τ₀</source>
        <translation>Anfangstemperatur τ₀</translation>
    </message>
    <message>
        <source>Initial Boltzmann temperature tau (paper: 0.9).</source>
        <translation>Anfängliche Boltzmann-Temperatur tau (Paper: 0,9).</translation>
    </message>
    <message>
        <source>Temperature decay</source>
        <translation>Temperaturabnahme</translation>
    </message>
    <message>
        <source>tau is multiplied by this after every learning step (paper: 0.9).</source>
        <translation>tau wird nach jedem Lernschritt mit diesem Wert multipliziert (Paper: 0,9).</translation>
    </message>
    <message>
        <source>Temperature floor τmin</source>
        <translation>Temperaturuntergrenze τmin</translation>
    </message>
    <message>
        <source>Floor of tau. 0 is the paper taken literally: after ~50 steps the choice is greedy.</source>
        <translation>Untergrenze von tau. 0 entspricht dem Paper wörtlich genommen: nach ~50 Schritten ist die Wahl gierig.</translation>
    </message>
    <message>
        <source>Exploration</source>
        <translation>Exploration</translation>
    </message>
    <message>
        <source>How the learned policy explores: boltzmann (the paper&apos;s softmax over Q/tau) or epsilon_greedy.</source>
        <translation>Wie die gelernte Strategie exploriert: boltzmann (die Softmax-Auswahl über Q/tau aus dem Paper) oder epsilon_greedy.</translation>
    </message>
    <message>
        <source>Exploration rate ε</source>
        <translation>Explorationsrate ε</translation>
    </message>
    <message>
        <source>Exploration probability of epsilon_greedy (not in the paper).</source>
        <translation>Explorationswahrscheinlichkeit von epsilon_greedy (nicht im Paper).</translation>
    </message>
    <message>
        <source>Update rule</source>
        <translation>Lernregel</translation>
    </message>
    <message>
        <source>Policy</source>
        <translation>Strategie</translation>
    </message>
    <message>
        <source>learned (Q-learning as in the paper) or a non-learning baseline: random, or largest_distance (head toward the largest distance, the behaviour-based rule the paper contrasts).</source>
        <translation>learned (Q-Learning wie im Paper) oder eine nicht lernende Vergleichsstrategie: random oder largest_distance (Richtung größter Abstand, die verhaltensbasierte Regel, der das Paper sich gegenüberstellt).</translation>
    </message>
    <message>
        <source>State encoding</source>
        <translation>Zustandskodierung</translation>
    </message>
    <message>
        <source>Far distance (binned)</source>
        <translation>Fernabstand (binned)</translation>
    </message>
    <message>
        <source>binned encoding: distances from this up are &apos;far&apos; (below it and from subhealth_mm up, &apos;mid&apos;).</source>
        <translation>Kodierung binned: Abstände ab diesem Wert sind „fern“ (darunter und ab subhealth_mm „mittel“).</translation>
    </message>
    <message>
        <source>Protection distance</source>
        <translation>Schutzabstand</translation>
    </message>
    <message>
        <source>Below this distance the robot backs up instead of choosing (paper: 170 mm, the robot&apos;s rear length).</source>
        <translation>Unterhalb dieses Abstands setzt der Roboter zurück, statt zu wählen (Paper: 170 mm, die hintere Länge des Roboters).</translation>
    </message>
    <message>
        <source>Sub-health distance</source>
        <translation>Subgesund-Abstand</translation>
    </message>
    <message>
        <source>A step is sub-health when any distance after it is below this (paper: 300 mm).</source>
        <translation>Ein Schritt ist subgesund, wenn danach irgendein Abstand unter diesem Wert liegt (Paper: 300 mm).</translation>
    </message>
    <message>
        <source>Protective backward move</source>
        <translation>Schützende Rückwärtsbewegung</translation>
    </message>
    <message>
        <source>1: the paper&apos;s protective backward move; 0: none (the robot may hit walls).</source>
        <translation>1: die schützende Rückwärtsbewegung aus dem Paper; 0: keine (der Roboter kann gegen Wände stoßen).</translation>
    </message>
    <message>
        <source>Forward move F</source>
        <translation>Vorwärtsbewegung F</translation>
    </message>
    <message>
        <source>Length of action F (paper: 100 mm).</source>
        <translation>Länge der Aktion F (Paper: 100 mm).</translation>
    </message>
    <message>
        <source>Backward move</source>
        <translation>Rückwärtsbewegung</translation>
    </message>
    <message>
        <source>Length of the protective backward move (paper: 100 mm).</source>
        <translation>Länge der schützenden Rückwärtsbewegung (Paper: 100 mm).</translation>
    </message>
    <message>
        <source>Turn L and R</source>
        <translation>Drehung L und R</translation>
    </message>
    <message>
        <source>Angle of actions L and R (paper: 15 deg).</source>
        <translation>Winkel der Aktionen L und R (Paper: 15°).</translation>
    </message>
    <message>
        <source>Sonar noise σ</source>
        <translation>Sonarrauschen σ</translation>
    </message>
    <message>
        <source>Standard deviation of Gaussian noise on each front sonar reading (the paper&apos;s real sonar is noisy; 0 is ideal).</source>
        <translation>Standardabweichung des gaußschen Rauschens auf jedem vorderen Sonarmesswert (das reale Sonar im Paper ist verrauscht; 0 ist ideal).</translation>
    </message>
    <message>
        <source>Rays per sonar cone</source>
        <translation>Strahlen pro Sonarkegel</translation>
    </message>
    <message>
        <source>Rays cast across each 30 deg sonar cone; the closest echo counts.</source>
        <translation>Über jeden 30°-Sonarkegel ausgesandte Strahlen; das nächste Echo zählt.</translation>
    </message>
    <message>
        <source>Drive speed</source>
        <translation>Fahrgeschwindigkeit</translation>
    </message>
    <message>
        <source>Speed of forward and backward moves (MobileSim&apos;s AmigoBot: 500; max 1000).</source>
        <translation>Geschwindigkeit der Vorwärts- und Rückwärtsbewegungen (AmigoBot in MobileSim: 500; max. 1000).</translation>
    </message>
    <message>
        <source>Turn speed</source>
        <translation>Drehgeschwindigkeit</translation>
    </message>
    <message>
        <source>Turn-in-place rate (AmigoBot max 300).</source>
        <translation>Drehrate auf der Stelle (AmigoBot max. 300).</translation>
    </message>
    <message>
        <source>Physics rate</source>
        <translation>Physikrate</translation>
    </message>
    <message>
        <source>Fixed physics sub-step rate; never varies during a run.</source>
        <translation>Feste Rate der Physik-Teilschritte; ändert sich während eines Laufs nie.</translation>
    </message>
    <message>
        <source>Step limit per episode</source>
        <translation>Schrittlimit pro Episode</translation>
    </message>
    <message>
        <source>Step limit of each episode (protection moves count).</source>
        <translation>Schrittlimit jeder Episode (Schutzbewegungen zählen mit).</translation>
    </message>
    <message>
        <source>Episodes</source>
        <translation>Episoden</translation>
    </message>
    <message>
        <source>Episodes per run; the Q-table is kept from one to the next.</source>
        <translation>Episoden pro Lauf; die Q-Tabelle bleibt von einer zur nächsten erhalten.</translation>
    </message>
    <message>
        <source>Random seed</source>
        <translation>Zufallsstartwert</translation>
    </message>
    <message>
        <source>Seed of the run&apos;s one random generator: same seed, same bytes.</source>
        <translation>Startwert des einzigen Zufallsgenerators des Laufs: gleicher Startwert, gleiche Bytes.</translation>
    </message>
    <message>
        <source>now</source>
        <translation>sofort</translation>
    </message>
    <message>
        <source>from the next episode</source>
        <translation>ab der nächsten Episode</translation>
    </message>
    <message>
        <source>after Reset learning</source>
        <translation>nach Lernen zurücksetzen</translation>
    </message>
    <message>
        <source>steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>State: rank (the paper&apos;s [left right front] ranks, 6 states), rank_health (12: rank and health), binned (60: near/mid/far per direction, and the ranks where levels tie).</source>
        <translation>Zustand: rank (die Ränge [links rechts vorne] aus dem Paper, 6 Zustände), rank_health (12: Rang und Gesundheit), binned (60: nah/mittel/fern je Richtung und die Ränge, wo Stufen gleich sind).</translation>
    </message>
    <message>
        <source>Trace decay λ</source>
        <translation>Spurabfall λ</translation>
    </message>
    <message>
        <source>q_lambda, sarsa_lambda: traces decay by beta * lambda per learning step, so a reward also moves the values of the steps before it; 0 is one-step learning (not in the paper).</source>
        <translation>q_lambda, sarsa_lambda: Spuren fallen je Lernschritt um beta * lambda ab, so bewegt eine Belohnung auch die Werte der Schritte davor; 0 ist Lernen in einem Schritt (nicht im Paper).</translation>
    </message>
    <message>
        <source>Trace kind</source>
        <translation>Art der Spur</translation>
    </message>
    <message>
        <source>q_lambda, sarsa_lambda: a visit sets its trace to 1 (replacing) or adds 1 to it (accumulating).</source>
        <translation>q_lambda, sarsa_lambda: ein Besuch setzt seine Spur auf 1 (replacing) oder zählt 1 dazu (accumulating).</translation>
    </message>
    <message>
        <source>Radial features per distance</source>
        <translation>Radiale Merkmale je Abstand</translation>
    </message>
    <message>
        <source>linear_q: Gaussian features on each of left, right and front, evenly spaced from 0 to rbf_max_mm.</source>
        <translation>linear_q: Gauß-Merkmale auf links, rechts und vorn, gleichmäßig verteilt von 0 bis rbf_max_mm.</translation>
    </message>
    <message>
        <source>Last radial centre</source>
        <translation>Letztes radiales Zentrum</translation>
    </message>
    <message>
        <source>linear_q: the farthest feature centre; longer distances count as this far.</source>
        <translation>linear_q: das fernste Merkmalszentrum; größere Abstände zählen als so weit.</translation>
    </message>
    <message>
        <source>Rank features</source>
        <translation>Rang-Merkmale</translation>
    </message>
    <message>
        <source>linear_q: 1 adds a feature per rank state (which distance is largest), which no sum of per-distance features can tell; 0 leaves the distances alone.</source>
        <translation>linear_q: 1 fügt ein Merkmal je Rangzustand hinzu (welcher Abstand am größten ist), was keine Summe von Merkmalen einzelner Abstände erkennt; 0 lässt die Abstände allein.</translation>
    </message>
    <message>
        <source>Update rule: q_learning (the paper), sarsa, expected_sarsa, q_lambda or sarsa_lambda (eligibility traces over the table), linear_q (weights over radial features of the distances instead of a table) or dqn (a small neural network with experience replay and a target network).</source>
        <translation>Lernregel: q_learning (das Paper), sarsa, expected_sarsa, q_lambda oder sarsa_lambda (Eligibility Traces über der Tabelle), linear_q (Gewichte über radialen Merkmalen der Abstände statt einer Tabelle) oder dqn (ein kleines neuronales Netz mit Experience Replay und Zielnetz).</translation>
    </message>
    <message>
        <source>Network width</source>
        <translation>Netzbreite</translation>
    </message>
    <message>
        <source>dqn: units in each hidden layer (ReLU).</source>
        <translation>dqn: Einheiten je verborgener Schicht (ReLU).</translation>
    </message>
    <message>
        <source>Hidden layers</source>
        <translation>Verborgene Schichten</translation>
    </message>
    <message>
        <source>dqn: hidden layers between the inputs and Q.</source>
        <translation>dqn: verborgene Schichten zwischen den Eingaben und Q.</translation>
    </message>
    <message>
        <source>Network learning rate</source>
        <translation>Lernrate des Netzes</translation>
    </message>
    <message>
        <source>dqn: Adam&apos;s step size on the Huber loss of the TD error (eta is the table&apos;s).</source>
        <translation>dqn: Schrittweite von Adam auf dem Huber-Verlust des TD-Fehlers (eta ist die der Tabelle).</translation>
    </message>
    <message>
        <source>Minibatch</source>
        <translation>Minibatch</translation>
    </message>
    <message>
        <source>dqn: transitions drawn from the replay ring for each training step.</source>
        <translation>dqn: Übergänge, die für jeden Trainingsschritt aus dem Replay-Ring gezogen werden.</translation>
    </message>
    <message>
        <source>Replay capacity</source>
        <translation>Replay-Kapazität</translation>
    </message>
    <message>
        <source>dqn: the last transitions kept for replay (the run&apos;s checkpoints keep them too).</source>
        <translation>dqn: die letzten Übergänge, die für Replay behalten werden (die Kontrollpunkte des Laufs behalten sie auch).</translation>
    </message>
    <message>
        <source>Target network sync</source>
        <translation>Abgleich des Zielnetzes</translation>
    </message>
    <message>
        <source>dqn: training steps between two copies of the network to the target network its TD targets come from.</source>
        <translation>dqn: Trainingsschritte zwischen zwei Kopien des Netzes in das Zielnetz, aus dem seine TD-Ziele kommen.</translation>
    </message>
</context>
<context>
    <name>Presets</name>
    <message>
        <source>QNav defaults</source>
        <translation>QNav-Standardwerte</translation>
    </message>
    <message>
        <source>The paper&apos;s method with QNav&apos;s defaults for what the paper leaves open (eta, beta, a temperature floor, sonar noise).</source>
        <translation>Die Methode des Papers mit den Standardwerten von QNav für das, was das Paper offenlässt (eta, beta, eine Temperaturuntergrenze, Sonarrauschen).</translation>
    </message>
    <message>
        <source>The paper&apos;s numbers</source>
        <translation>Die Zahlen des Papers</translation>
    </message>
    <message>
        <source>Q-learning with the paper&apos;s numbers (tau0 0.9 decaying by 0.9 a step, 170 mm protection, 300 mm sub-health, 100 mm and 15 deg actions); QNav&apos;s defaults elsewhere.</source>
        <translation>Q-Learning mit den Zahlen des Papers (tau0 0,9, pro Schritt um den Faktor 0,9 abnehmend, 170 mm Schutz, 300 mm subgesund, Aktionen mit 100 mm und 15°); sonst die Standardwerte von QNav.</translation>
    </message>
    <message>
        <source>The paper taken literally</source>
        <translation>Das Paper wörtlich genommen</translation>
    </message>
    <message>
        <source>tau decays to 0 (no floor) and the sonar is noiseless: after about 50 steps the choice is greedy and the robot soon locks into a two-step loop (L, R, L, R in place, or F into a wall and backed off by the protection move); about one run in ten gets out within 1000 steps (see the tau-to-zero scenario).</source>
        <translation>tau fällt auf 0 (keine Untergrenze) und das Sonar ist rauschfrei: nach etwa 50 Schritten ist die Wahl gierig und der Roboter gerät bald in eine Zwei-Schritt-Schleife (L, R, L, R auf der Stelle oder F gegen eine Wand und von der Schutzbewegung zurückgesetzt); etwa jeder zehnte Lauf kommt innerhalb von 1000 Schritten hinaus (siehe das Szenario tau-to-zero).</translation>
    </message>
    <message>
        <source>SARSA</source>
        <translation>SARSA</translation>
    </message>
    <message>
        <source>On-policy SARSA instead of Q-learning; everything else as the defaults.</source>
        <translation>On-Policy-SARSA statt Q-Learning; alles andere wie bei den Standardwerten.</translation>
    </message>
    <message>
        <source>Expected SARSA</source>
        <translation>Expected SARSA</translation>
    </message>
    <message>
        <source>Expected SARSA instead of Q-learning.</source>
        <translation>Expected SARSA statt Q-Learning.</translation>
    </message>
    <message>
        <source>Epsilon-greedy Q-learning</source>
        <translation>Epsilon-gieriges Q-Learning</translation>
    </message>
    <message>
        <source>Q-learning exploring epsilon-greedily (epsilon 0.1) instead of by Boltzmann selection.</source>
        <translation>Q-Learning mit epsilon-gieriger Exploration (epsilon 0,1) statt Boltzmann-Auswahl.</translation>
    </message>
    <message>
        <source>Head toward the largest distance</source>
        <translation>Richtung größter Abstand</translation>
    </message>
    <message>
        <source>No learning: F when the front distance is largest, else turn toward the larger side. The behaviour-based approach the paper&apos;s introduction contrasts.</source>
        <translation>Kein Lernen: F, wenn der vordere Abstand am größten ist, sonst Drehung zur größeren Seite. Der verhaltensbasierte Ansatz, dem die Einleitung des Papers sich gegenüberstellt.</translation>
    </message>
    <message>
        <source>Random policy</source>
        <translation>Zufallsstrategie</translation>
    </message>
    <message>
        <source>No learning: L, R and F with equal probability.</source>
        <translation>Kein Lernen: L, R und F mit gleicher Wahrscheinlichkeit.</translation>
    </message>
    <message>
        <source>Noiseless sonar</source>
        <translation>Rauschfreies Sonar</translation>
    </message>
    <message>
        <source>Ideal sonar: the rank state flips on tiny differences and the robot can dither in place.</source>
        <translation>Ideales Sonar: der Rangzustand kippt bei winzigen Unterschieden und der Roboter kann auf der Stelle hin und her zucken.</translation>
    </message>
    <message>
        <source>Large discount</source>
        <translation>Großer Diskontfaktor</translation>
    </message>
    <message>
        <source>beta = 0.95: turning in place between two rewarded states collects reward forever.</source>
        <translation>beta = 0.95: Drehen auf der Stelle zwischen zwei belohnten Zuständen sammelt endlos Belohnung.</translation>
    </message>
    <message>
        <source>No protection move</source>
        <translation>Keine Schutzbewegung</translation>
    </message>
    <message>
        <source>The protective backward move is off: the robot hits walls and must learn from sub-health punishment alone.</source>
        <translation>Die schützende Rückwärtsbewegung ist aus: der Roboter stößt gegen Wände und muss allein aus der Subgesund-Bestrafung lernen.</translation>
    </message>
    <message>
        <source>Rank and health state</source>
        <translation>Rang- und Gesundheitszustand</translation>
    </message>
    <message>
        <source>12 states: the rank state and whether it is sub-health.</source>
        <translation>12 Zustände: der Rangzustand und ob er subgesund ist.</translation>
    </message>
    <message>
        <source>Binned distances</source>
        <translation>Abstände in Stufen</translation>
    </message>
    <message>
        <source>60 states: near/mid/far per direction, and the ranks where levels tie.</source>
        <translation>60 Zustände: nah/mittel/fern je Richtung und die Ränge, wo Stufen gleich sind.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>parameter set</source>
        <translation>Parametersatz</translation>
    </message>
    <message>
        <source>Escape rate, episode 1 (Wilson 95% interval)</source>
        <translation>Fluchtquote, Episode 1 (Wilson-95-%-Intervall)</translation>
    </message>
    <message>
        <source>escape rate</source>
        <translation>Fluchtquote</translation>
    </message>
    <message>
        <source>runs that got out (%)</source>
        <translation>Läufe, die hinausfanden (%)</translation>
    </message>
    <message>
        <source>95% interval</source>
        <translation>95-%-Intervall</translation>
    </message>
    <message>
        <source>box: quartiles and median; whiskers: 10th to 90th percentile</source>
        <translation>Box: Quartile und Median; Whisker: 10. bis 90. Perzentil</translation>
    </message>
    <message>
        <source>step limit (did not get out)</source>
        <translation>Schrittlimit (nicht hinausgefunden)</translation>
    </message>
    <message>
        <source>Learning curve: median steps per episode (Q-table kept)</source>
        <translation>Lernkurve: Median der Schritte pro Episode (Q-Tabelle beibehalten)</translation>
    </message>
    <message>
        <source>episode</source>
        <translation>Episode</translation>
    </message>
    <message>
        <source>median steps in the episode</source>
        <translation>Median der Schritte in der Episode</translation>
    </message>
    <message>
        <source>Steps to exit, episode 1</source>
        <translation>Schritte bis zum Ausgang, Episode 1</translation>
    </message>
    <message>
        <source>steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>Collisions per run, episode 1</source>
        <translation>Kollisionen pro Lauf, Episode 1</translation>
    </message>
    <message>
        <source>blocked moves</source>
        <translation>blockierte Bewegungen</translation>
    </message>
    <message>
        <source>Backward (protection) moves per run, episode 1</source>
        <translation>Rückwärtsbewegungen (Schutz) pro Lauf, Episode 1</translation>
    </message>
    <message>
        <source>backward moves</source>
        <translation>Rückwärtsbewegungen</translation>
    </message>
    <message>
        <source>%1: %2 parameter sets over seeds %3 to %4</source>
        <translation>%1: %2 Parametersätze über die Startwerte %3 bis %4</translation>
    </message>
    <message>
        <source>Made by QNav</source>
        <translation>Erstellt mit QNav</translation>
    </message>
    <message>
        <source>%1: unknown figure format (use .png or .svg)</source>
        <translation>%1: unbekanntes Abbildungsformat (verwenden Sie .png oder .svg)</translation>
    </message>
    <message>
        <source>%1: cannot create the directory</source>
        <translation>%1: Verzeichnis kann nicht erstellt werden</translation>
    </message>
    <message>
        <source>Q-values of states %1 (paper Fig. 11)</source>
        <translation>Q-Werte der Zustände %1 (Paper Abb. 11)</translation>
    </message>
    <message>
        <source> and </source>
        <translation> und </translation>
    </message>
    <message>
        <source>step %1 (the paper: backward moves rare after it)</source>
        <translation>Schritt %1 (laut Paper danach selten Rückwärtsbewegungen)</translation>
    </message>
    <message>
        <source>greedy policy settled</source>
        <translation>gierige Strategie stabil</translation>
    </message>
    <message>
        <source>Q-values settled</source>
        <translation>Q-Werte stabil</translation>
    </message>
    <message>
        <source>Trajectory of the robot, coloured by time (paper Fig. 8)</source>
        <translation>Trajektorie des Roboters, nach Zeit eingefärbt (Paper Abb. 8)</translation>
    </message>
    <message>
        <source>, episode %1: </source>
        <translation>, Episode %1: </translation>
    </message>
    <message>
        <source>got out after %1 steps</source>
        <translation>nach %1 Schritten hinausgefunden</translation>
    </message>
    <message>
        <source>did not get out in %1 steps</source>
        <translation>in %1 Schritten nicht hinausgefunden</translation>
    </message>
    <message>
        <source>x (m)</source>
        <translation>x (m)</translation>
    </message>
    <message>
        <source>y (m)</source>
        <translation>y (m)</translation>
    </message>
    <message>
        <source>start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>exit</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <source>time (step)</source>
        <translation>Zeit (Schritt)</translation>
    </message>
    <message>
        <source>0 (start)</source>
        <translation>0 (Start)</translation>
    </message>
    <message>
        <source>wall</source>
        <translation>Wand</translation>
    </message>
    <message>
        <source>cone</source>
        <translation>Kegel</translation>
    </message>
    <message>
        <source>box</source>
        <translation>Kiste</translation>
    </message>
    <message>
        <source>exit region</source>
        <translation>Ausgangsbereich</translation>
    </message>
    <message>
        <source>start pose</source>
        <translation>Startpose</translation>
    </message>
    <message>
        <source>robot&apos;s path</source>
        <translation>Weg des Roboters</translation>
    </message>
    <message>
        <source>robot at the end</source>
        <translation>Roboter am Ende</translation>
    </message>
    <message>
        <source>learned</source>
        <translation>gelernt</translation>
    </message>
    <message>
        <source>random</source>
        <translation>zufällig</translation>
    </message>
    <message>
        <source>largest-distance</source>
        <translation>größter Abstand</translation>
    </message>
    <message>
        <source>L (turn left %L1°)</source>
        <translation>L (links drehen %L1°)</translation>
    </message>
    <message>
        <source>R (turn right %L1°)</source>
        <translation>R (rechts drehen %L1°)</translation>
    </message>
    <message>
        <source>F (forward %L1 mm)</source>
        <translation>F (vorwärts %L1 mm)</translation>
    </message>
    <message>
        <source>Back (protective, %L1 mm)</source>
        <translation>Zurück (schützend, %L1 mm)</translation>
    </message>
    <message>
        <source>No update on a protection move.</source>
        <translation>Keine Aktualisierung bei einer Schutzbewegung.</translation>
    </message>
    <message>
        <source>No update: the %1 policy does not learn.</source>
        <translation>Keine Aktualisierung: die Strategie %1 lernt nicht.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Step %1&lt;/b&gt; of episode %2 &amp;nbsp; t = %3 s&lt;br&gt;</source>
        <translation>&lt;b&gt;Schritt %1&lt;/b&gt; von Episode %2 &amp;nbsp; t = %3 s&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Sonar&lt;/b&gt; (mm): </source>
        <translation>&lt;b&gt;Sonar&lt;/b&gt; (mm): </translation>
    </message>
    <message>
        <source>&lt;b&gt;Grouped&lt;/b&gt;: left = min(s0, s1) = %1, right = min(s4, s5) = %2, front = min(s2, s3) = %3&lt;br&gt;</source>
        <translation>&lt;b&gt;Gruppiert&lt;/b&gt;: links = min(s0, s1) = %1, rechts = min(s4, s5) = %2, vorne = min(s2, s3) = %3&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Protection&lt;/b&gt;: %1 mm &amp;lt; %2 mm, so the robot backs up %3 mm (no choice, no update)&lt;br&gt;</source>
        <translation>&lt;b&gt;Schutz&lt;/b&gt;: %1 mm &amp;lt; %2 mm, daher setzt der Roboter %3 mm zurück (keine Wahl, keine Aktualisierung)&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Protection&lt;/b&gt;: %1 mm &amp;lt; %2 mm, but the last move was already protective: the learner chooses (guard)&lt;br&gt;</source>
        <translation>&lt;b&gt;Schutz&lt;/b&gt;: %1 mm &amp;lt; %2 mm, aber die letzte Bewegung war bereits schützend: die Lernregel wählt (Sperre)&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Protection&lt;/b&gt;: closest %1 mm ≥ %2 mm, the learner chooses&lt;br&gt;</source>
        <translation>&lt;b&gt;Schutz&lt;/b&gt;: nächster Abstand %1 mm ≥ %2 mm, die Lernregel wählt&lt;br&gt;</translation>
    </message>
    <message>
        <source>ε-greedy, ε = %1</source>
        <translation>ε-gierig, ε = %1</translation>
    </message>
    <message>
        <source>Boltzmann, τ ≈ 0 (greedy)</source>
        <translation>Boltzmann, τ ≈ 0 (gierig)</translation>
    </message>
    <message>
        <source>Boltzmann, τ = %1</source>
        <translation>Boltzmann, τ = %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Probabilities&lt;/b&gt;: P(L) = %1 &amp;nbsp; P(R) = %2 &amp;nbsp; P(F) = %3 &amp;nbsp;(%4)&lt;br&gt;</source>
        <translation>&lt;b&gt;Wahrscheinlichkeiten&lt;/b&gt;: P(L) = %1 &amp;nbsp; P(R) = %2 &amp;nbsp; P(F) = %3 &amp;nbsp;(%4)&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Action&lt;/b&gt;: %1%2&lt;br&gt;</source>
        <translation>&lt;b&gt;Aktion&lt;/b&gt;: %1%2&lt;br&gt;</translation>
    </message>
    <message>
        <source> &amp;mdash; &lt;span style=&apos;color:#c00&apos;&gt;collision&lt;/span&gt;</source>
        <translation> &amp;mdash; &lt;span style=&apos;color:#c00&apos;&gt;Kollision&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;After&lt;/b&gt;: left %1, right %2, front %3 → s&apos; = %4; closest %5 mm %6 %7 mm: &lt;b&gt;%8&lt;/b&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Danach&lt;/b&gt;: links %1, rechts %2, vorne %3 → s&apos; = %4; nächster Abstand %5 mm %6 %7 mm: &lt;b&gt;%8&lt;/b&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>sub-health</source>
        <translation>subgesund</translation>
    </message>
    <message>
        <source>health</source>
        <translation>gesund</translation>
    </message>
    <message>
        <source>&lt;b&gt;Reward&lt;/b&gt;: R&lt;sub&gt;%1&lt;/sub&gt;(%2, %3) = %4&lt;br&gt;</source>
        <translation>&lt;b&gt;Belohnung&lt;/b&gt;: R&lt;sub&gt;%1&lt;/sub&gt;(%2, %3) = %4&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Update&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Aktualisierung&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;span style=&apos;color:#080&apos;&gt;&lt;b&gt;Reached the exit&lt;/b&gt; (no bootstrap)&lt;/span&gt;</source>
        <translation>&lt;br&gt;&lt;span style=&apos;color:#080&apos;&gt;&lt;b&gt;Ausgang erreicht&lt;/b&gt; (kein Bootstrap)&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;span style=&apos;color:#a60&apos;&gt;&lt;b&gt;Step limit reached&lt;/b&gt;&lt;/span&gt;</source>
        <translation>&lt;br&gt;&lt;span style=&apos;color:#a60&apos;&gt;&lt;b&gt;Schrittlimit erreicht&lt;/b&gt;&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&amp;Scenarios</source>
        <translation>&amp;Szenarien</translation>
    </message>
    <message>
        <source>Export fi&amp;gures (Figs. 8 to 11 and report)…</source>
        <translation>Abbildun&amp;gen exportieren (Abb. 8 bis 11 und Bericht)…</translation>
    </message>
    <message>
        <source>The same files as qnav-cli reproduce, for the current run</source>
        <translation>Dieselben Dateien, die qnav-cli reproduziert, für den aktuellen Lauf</translation>
    </message>
    <message>
        <source>Cannot load the scenario</source>
        <translation>Das Szenario kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Scenario: %1</source>
        <translation>Szenario: %1</translation>
    </message>
    <message>
        <source>Export the paper&apos;s figures into</source>
        <translation>Abbildungen des Papers exportieren nach</translation>
    </message>
    <message>
        <source>Cannot export the figures</source>
        <translation>Die Abbildungen können nicht exportiert werden</translation>
    </message>
    <message>
        <source>Wrote Figs. 8 to 11 (.png, .svg, .csv) and report.md into %1</source>
        <translation>Abb. 8 bis 11 (.png, .svg, .csv) und report.md nach %1 geschrieben</translation>
    </message>
    <message>
        <source>The bundled maze %1 is not installed.</source>
        <translation>Das mitgelieferte Labyrinth %1 ist nicht installiert.</translation>
    </message>
    <message>
        <source>Nothing has run yet: run some steps first (Space or N).</source>
        <translation>Es wurde noch nichts ausgeführt: Führen Sie zuerst einige Schritte aus (Leertaste oder N).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Protection&lt;/b&gt;: off (closest %1 mm), the learner chooses&lt;br&gt;</source>
        <translation>&lt;b&gt;Schutz&lt;/b&gt;: aus (nächster Abstand %1 mm), die Lernregel wählt&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;State&lt;/b&gt; s = %1 &amp;nbsp;(%2)&lt;br&gt;</source>
        <translation>&lt;b&gt;Zustand&lt;/b&gt; s = %1 &amp;nbsp;(%2)&lt;br&gt;</translation>
    </message>
    <message>
        <source>δ = r%1 − %2 = %3%4 − %5 = %6</source>
        <translation>δ = r%1 − %2 = %3%4 − %5 = %6</translation>
    </message>
    <message>
        <source> + β × next value</source>
        <translation> + β × nächster Wert</translation>
    </message>
    <message>
        <source>Traces cut (Watkins): the action was not the greedy one; </source>
        <translation>Spuren gekappt (Watkins): die Aktion war nicht die gierige; </translation>
    </message>
    <message>
        <source>Traces decayed by β × λ = %1; </source>
        <translation>Spuren abgefallen um β × λ = %1; </translation>
    </message>
    <message>
        <source>every traced value moves by η × δ × e = %1 × e:</source>
        <translation>jeder Wert mit Spur bewegt sich um η × δ × e = %1 × e:</translation>
    </message>
    <message>
        <source>Q(%1, %2): %3 → %4 (e = %5)</source>
        <translation>Q(%1, %2): %3 → %4 (e = %5)</translation>
    </message>
    <message numerus="yes">
        <source>and %n more</source>
        <translation>
            <numerusform>und %n weiterer</numerusform>
            <numerusform>und %n weitere</numerusform>
        </translation>
    </message>
    <message>
        <source>w(%1, %2): %3 → %4 (φ = %5)</source>
        <translation>w(%1, %2): %3 → %4 (φ = %5)</translation>
    </message>
    <message>
        <source>Q(o, %1): %2 → %3</source>
        <translation>Q(o, %1): %2 → %3</translation>
    </message>
    <message>
        <source>Step η / |φ|² × δ = %1 / %2 × δ = %3; each w(f, %4) moves by it times φ(f), the most active:</source>
        <translation>Schritt η / |φ|² × δ = %1 / %2 × δ = %3; jedes w(f, %4) bewegt sich um ihn mal φ(f), die aktivsten:</translation>
    </message>
    <message>
        <source>Target r%1 = %2 (the target network&apos;s best next value)</source>
        <translation>Ziel r%1 = %2 (der beste nächste Wert des Zielnetzes)</translation>
    </message>
    <message>
        <source>Adam step (rate %1) on a minibatch of %2 transitions drawn from the replay ring: mean Huber loss %3</source>
        <translation>Adam-Schritt (Rate %1) auf einem Minibatch von %2 Übergängen aus dem Replay-Ring: mittlerer Huber-Verlust %3</translation>
    </message>
    <message>
        <source>Stored for replay; training begins when the ring holds %1 transitions</source>
        <translation>Für Replay gespeichert; das Training beginnt, wenn der Ring %1 Übergänge hält</translation>
    </message>
    <message>
        <source>The paper&apos;s Figs. 10 and 11 follow a Q-table of states; this run learns with %1, which has none. Choose a tabular update rule in Parameters and Reset learning to export them.</source>
        <translation>Die Abb. 10 und 11 des Papers folgen einer Q-Tabelle von Zuständen; dieser Lauf lernt mit %1, das keine hat. Wählen Sie in Parameter eine tabellarische Lernregel und Lernen zurücksetzen, um sie zu exportieren.</translation>
    </message>
</context>
<context>
    <name>Scenarios</name>
    <message>
        <source>The paper&apos;s run</source>
        <translation>Der Lauf des Papers</translation>
    </message>
    <message>
        <source>The spiral of Fig. 1 with the paper&apos;s numbers (tau0 0.9 decaying by 0.9 a step, 170 mm protection, 300 mm sub-health, 100 mm and 15 degree actions) and QNav&apos;s defaults for what the paper leaves open. Nearly every run gets out, the median run in about 240 steps (the paper&apos;s maze allowed about 300). Watch the action history (Fig. 9): in most runs the robot backs up (code 3) less often after step 150 than before it, and in most it never backs up after step 150 at all, as the paper reports.</source>
        <translation>Die Spirale aus Abb. 1 mit den Werten des Papers (tau0 0,9, pro Schritt um den Faktor 0,9 abklingend, 170 mm Schutz, 300 mm subgesund, Aktionen von 100 mm und 15°) und den Standardwerten von QNav für das, was das Paper offenlässt. Fast jeder Lauf findet hinaus, der mittlere Lauf in etwa 240 Schritten (das Labyrinth des Papers erlaubte etwa 300). Beobachten Sie den Aktionsverlauf (Abb. 9): In den meisten Läufen setzt der Roboter nach Schritt 150 seltener zurück (Code 3) als davor, und in den meisten setzt er nach Schritt 150 überhaupt nicht mehr zurück, wie das Paper berichtet.</translation>
    </message>
    <message>
        <source>The paper taken literally: tau decays to 0</source>
        <translation>Das Paper wörtlich genommen: tau klingt auf 0 ab</translation>
    </message>
    <message>
        <source>tau keeps shrinking by 0.9 a step with no floor, and the sonar is noiseless: after about 50 steps the robot always takes the action with the largest Q-value. It soon locks into a two-step loop, turning L, R, L, R in place or driving F into a wall and being backed off by the protection move, over and over. Only about one run in ten gets out within 1000 steps, against nearly all with the defaults.</source>
        <translation>tau schrumpft ohne Untergrenze weiter um den Faktor 0,9 pro Schritt, und das Sonar ist rauschfrei: Nach etwa 50 Schritten wählt der Roboter immer die Aktion mit dem größten Q-Wert. Bald verfängt er sich in einer Zwei-Schritt-Schleife, dreht sich auf der Stelle L, R, L, R oder fährt F in eine Wand und wird von der Schutzbewegung zurückgesetzt, immer wieder. Nur etwa jeder zehnte Lauf findet innerhalb von 1000 Schritten hinaus, gegenüber fast allen mit den Standardwerten.</translation>
    </message>
    <message>
        <source>Noiseless sonar: the robot dithers</source>
        <translation>Rauschfreies Sonar: Der Roboter pendelt</translation>
    </message>
    <message>
        <source>Ideal sonar, everything else as the defaults. Between walls the rank state flips on a few millimetres of difference, and where both flips pay (R in 132 and L in 312 both earn 5 in Fig. 5) the robot swings L, R, L, R in place. Compared with the defaults&apos; 50 mm of noise, L-R alternations are about three times as frequent and only about half the runs get out within 1000 steps: a little noise breaks the ties.</source>
        <translation>Ideales Sonar, alles andere wie bei den Standardwerten. Zwischen Wänden kippt der Rangzustand bei wenigen Millimetern Unterschied, und wo sich beide Wechsel lohnen (R in 132 und L in 312 bringen in Abb. 5 beide 5 ein), pendelt der Roboter auf der Stelle L, R, L, R. Verglichen mit den 50 mm Rauschen der Standardwerte sind L-R-Wechsel etwa dreimal so häufig, und nur etwa die Hälfte der Läufe findet innerhalb von 1000 Schritten hinaus: Ein wenig Rauschen löst die Gleichstände auf.</translation>
    </message>
    <message>
        <source>A large discount: turning in place pays forever</source>
        <translation>Ein großer Diskontfaktor: Drehen auf der Stelle lohnt sich ewig</translation>
    </message>
    <message>
        <source>beta = 0.95: the value of the next state counts almost as much as the reward itself, so turning in place between two states whose turns are rewarded (R in 123 pays 1, then L in 312 pays 5 and leads back to 123) looks as good as driving on. Watch the robot stop in a corridor and spin: most of its steps become turns, and only about half the runs get out within 1000 steps, against nearly all with beta = 0.2.</source>
        <translation>beta = 0.95: Der Wert des nächsten Zustands zählt fast so viel wie die Belohnung selbst, sodass Drehen auf der Stelle zwischen zwei Zuständen, deren Drehungen belohnt werden (R in 123 bringt 1, dann bringt L in 312 5 und führt zurück zu 123), so gut aussieht wie Weiterfahren. Beobachten Sie, wie der Roboter in einem Gang anhält und sich dreht: Die meisten seiner Schritte werden zu Drehungen, und nur etwa die Hälfte der Läufe findet innerhalb von 1000 Schritten hinaus, gegenüber fast allen mit beta = 0.2.</translation>
    </message>
    <message>
        <source>No protection move</source>
        <translation>Keine Schutzbewegung</translation>
    </message>
    <message>
        <source>The protective backward move is off: nothing stops the robot at 170 mm, so it drives into walls (each blocked move counts as a collision) and learns to keep off them from the sub-health punishments of Fig. 6 alone. Watch the collisions: more than twice as many as with protection, and more than half the runs hit a wall at least once (about a quarter with protection). Yet it gets out just as often and a little sooner, since backing up costs steps too.</source>
        <translation>Die schützende Rückwärtsbewegung ist aus: Nichts hält den Roboter bei 170 mm an, also fährt er in Wände (jede blockierte Bewegung zählt als Kollision) und lernt allein durch die Bestrafungen der Subgesund-Tabelle (Abb. 6), sich von ihnen fernzuhalten. Beobachten Sie die Kollisionen: mehr als doppelt so viele wie mit Schutz, und mehr als die Hälfte der Läufe trifft mindestens einmal eine Wand (mit Schutz etwa ein Viertel). Trotzdem findet er ebenso oft hinaus und etwas früher, denn auch das Zurücksetzen kostet Schritte.</translation>
    </message>
    <message>
        <source>The field test: a maze of cones and boxes</source>
        <translation>Der Feldtest: ein Labyrinth aus Kegeln und Kisten</translation>
    </message>
    <message>
        <source>The maze of the paper&apos;s field test (Fig. 7): the inner wall of the spiral is a line of plastic cones, the outer loop a row of boxes, and sonar rays can slip between the cones. With the paper&apos;s numbers nearly every run gets out, the median run in about 220 steps, with only a few backward moves.</source>
        <translation>Das Labyrinth aus dem Feldtest des Papers (Abb. 7): Die innere Wand der Spirale ist eine Reihe von Kunststoffkegeln, die äußere Schleife eine Reihe von Kisten, und Sonarstrahlen können zwischen den Kegeln hindurchschlüpfen. Mit den Werten des Papers findet fast jeder Lauf hinaus, der mittlere Lauf in etwa 220 Schritten, mit nur wenigen Rückwärtsbewegungen.</translation>
    </message>
    <message>
        <source>Teaching a wrong habit: F rewarded in sub-health</source>
        <translation>Eine falsche Gewohnheit beibringen: F in der Subgesund-Tabelle belohnt</translation>
    </message>
    <message>
        <source>The sub-health table (Fig. 6) is edited so that F earns +5 in every state instead of a punishment. The robot learns to drive at the walls: F into sub-health, the protection move backs it off, F again. Watch the backward moves (code 3 in Fig. 9) pile up into the hundreds and the collisions multiply; only about one run in three gets out within 1000 steps. &quot;Restore the paper&apos;s values&quot; in the Reward tables dock undoes it.</source>
        <translation>Die Subgesund-Tabelle (Abb. 6) wird so bearbeitet, dass F in jedem Zustand +5 statt einer Bestrafung einbringt. Der Roboter lernt, auf die Wände zuzufahren: F in den subgesunden Bereich, die Schutzbewegung setzt ihn zurück, wieder F. Beobachten Sie, wie sich die Rückwärtsbewegungen (Code 3 in Abb. 9) zu Hunderten anhäufen und sich die Kollisionen vervielfachen; nur etwa jeder dritte Lauf findet innerhalb von 1000 Schritten hinaus. „Werte des Papers wiederherstellen“ im Dock Belohnungstabellen macht es rückgängig.</translation>
    </message>
    <message>
        <source>Eligibility traces pass the reward back</source>
        <translation>Eligibility Traces geben die Belohnung zurück</translation>
    </message>
    <message>
        <source>SARSA(lambda): every state and action of the episode keeps a trace, 1 when it is taken and beta x lambda = 0.16 of it less for each learning step since, and each step&apos;s TD error moves every traced value by eta x delta times its trace. Watch This step list the values a step moved: about three at once on average, against exactly one for the paper&apos;s Q-learning, and in Fig. 10 several lines move together. The robot still gets out of nearly every run.</source>
        <translation>SARSA(lambda): jeder Zustand und jede Aktion der Episode behält eine Spur, 1, wenn sie gewählt wird, und für jeden Lernschritt seither um den Faktor beta x lambda = 0,16 kleiner, und der TD-Fehler jedes Schritts bewegt jeden Wert mit Spur um eta x delta mal seine Spur. Sehen Sie, wie Dieser Schritt die Werte auflistet, die ein Schritt bewegt hat: im Mittel etwa drei auf einmal, gegen genau einen beim Q-Learning des Papers, und in Abb. 10 bewegen sich mehrere Linien gemeinsam. Der Roboter kommt trotzdem in fast jedem Lauf hinaus.</translation>
    </message>
    <message>
        <source>A table against a neural network</source>
        <translation>Eine Tabelle gegen ein neuronales Netz</translation>
    </message>
    <message>
        <source>The same robot and rewards, but Q comes from a small neural network (DQN) trained on minibatches of replayed transitions instead of a table of six states. It starts slower: its first episode takes about half again as many steps as the table&apos;s on the same seeds, since its values begin as random weights and it trains only once its replay ring holds a minibatch. By episode 5 both get out of nearly every run in about the same number of steps. Watch the learning curve, and This step&apos;s loss.</source>
        <translation>Derselbe Roboter und dieselben Belohnungen, aber Q kommt aus einem kleinen neuronalen Netz (DQN), trainiert auf Minibatches wiedergespielter Übergänge statt aus einer Tabelle von sechs Zuständen. Es beginnt langsamer: seine erste Episode braucht bei denselben Seeds etwa anderthalbmal so viele Schritte wie die der Tabelle, denn seine Werte beginnen als zufällige Gewichte, und es trainiert erst, wenn sein Replay-Ring einen Minibatch hält. Bis Episode 5 kommen beide in fast jedem Lauf in etwa gleich vielen Schritten hinaus. Achten Sie auf die Lernkurve und den Verlust in Dieser Schritt.</translation>
    </message>
</context>
<context>
    <name>StateLegend</name>
    <message>
        <source>ranks of left, right, front, 1 = smallest; sub: a distance below %1 mm, health: none</source>
        <translation>Ränge von links, rechts, vorne, 1 = kleinster; sub: ein Abstand unter %1 mm, health: keiner</translation>
    </message>
    <message>
        <source>levels of left, right, front: n(ear) below %1 mm, m(id) below %2 mm, f(ar) from %2 mm; then their ranks, 1 = smallest</source>
        <translation>Stufen von links, rechts, vorne: n (nah) unter %1 mm, m (mittel) unter %2 mm, f (fern) ab %2 mm; dann ihre Ränge, 1 = kleinster</translation>
    </message>
    <message>
        <source>ranks of left, right, front; 1 = smallest</source>
        <translation>Ränge von links, rechts, vorne; 1 = kleinster</translation>
    </message>
</context>
<context>
    <name>SweepHeatMap</name>
    <message>
        <source>Escape rate</source>
        <translation>Fluchtquote</translation>
    </message>
    <message>
        <source>Median steps to exit</source>
        <translation>Median der Schritte bis zum Ausgang</translation>
    </message>
    <message>
        <source>%1, episode 1, %2 seeds per cell</source>
        <translation>%1, Episode 1, %2 Startwerte pro Zelle</translation>
    </message>
    <message>
        <source>the share of seeds whose robot got out</source>
        <translation>der Anteil der Startwerte, deren Roboter hinausfand</translation>
    </message>
    <message>
        <source>a run that did not get out counts as its step limit, %1</source>
        <translation>ein Lauf, der nicht hinausfand, zählt als sein Schrittlimit, %1</translation>
    </message>
    <message>
        <source>defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <source>(not on this grid)</source>
        <translation>(nicht in diesem Raster)</translation>
    </message>
</context>
<context>
    <name>ValueRowText</name>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>front</source>
        <translation>vorne</translation>
    </message>
    <message>
        <source>%1 near %2 mm</source>
        <translation>%1 bei %2 mm</translation>
    </message>
    <message>
        <source>bias</source>
        <translation>Bias</translation>
    </message>
    <message>
        <source>rank %1</source>
        <translation>Rang %1</translation>
    </message>
</context>
<context>
    <name>qnav::ActionHistoryChart</name>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>0 L</source>
        <translation>0 L</translation>
    </message>
    <message>
        <source>1 R</source>
        <translation>1 R</translation>
    </message>
    <message>
        <source>2 F</source>
        <translation>2 F</translation>
    </message>
    <message>
        <source>3 Back</source>
        <translation>3 Zurück</translation>
    </message>
    <message>
        <source>Action switching history (paper Fig. 9)</source>
        <translation>Verlauf der Aktionswechsel (Paper Abb. 9)</translation>
    </message>
</context>
<context>
    <name>qnav::ActionValueTableModel</name>
    <message>
        <source>Q(%1, %2) = %3%4</source>
        <translation>Q(%1, %2) = %3%4</translation>
    </message>
    <message>
        <source> (greedy)</source>
        <translation> (gierig)</translation>
    </message>
    <message>
        <source>Probability of choosing %1 in state %2 at tau = %3</source>
        <translation>Wahrscheinlichkeit, %1 in Zustand %2 bei tau = %3 zu wählen</translation>
    </message>
    <message>
        <source>State %1: %2</source>
        <translation>Zustand %1: %2</translation>
    </message>
    <message>
        <source>w(%1, %2) = %3</source>
        <translation>w(%1, %2) = %3</translation>
    </message>
    <message>
        <source>Feature %1: %2</source>
        <translation>Merkmal %1: %2</translation>
    </message>
</context>
<context>
    <name>qnav::ActionValueToggleGrid</name>
    <message>
        <source>Show only the %1 lines</source>
        <translation>Nur die %1-Linien anzeigen</translation>
    </message>
    <message>
        <source>Show only this state&apos;s lines (click again on another to switch)</source>
        <translation>Nur die Linien dieses Zustands anzeigen (zum Wechseln erneut auf einen anderen klicken)</translation>
    </message>
    <message>
        <source>Q(%1, %2)</source>
        <translation>Q(%1, %2)</translation>
    </message>
    <message>
        <source>all</source>
        <translation>alle</translation>
    </message>
    <message>
        <source>%1 states: too many to pick here; the chart shows them all</source>
        <translation>%1 Zustände: zu viele zum Auswählen; das Diagramm zeigt sie alle</translation>
    </message>
    <message>
        <source>Linear Q has no states: the chart shows the weights of its %1 features, w(f, L), w(f, R), w(f, F) for each</source>
        <translation>Linear Q hat keine Zustände: das Diagramm zeigt die Gewichte seiner %1 Merkmale, je w(f, L), w(f, R), w(f, F)</translation>
    </message>
    <message>
        <source>DQN has no table of values to draw here: its Q-values are the network&apos;s outputs at each observation (This step writes them).</source>
        <translation>DQN hat keine Wertetabelle, die hier gezeichnet werden kann: seine Q-Werte sind die Ausgaben des Netzes bei jeder Beobachtung (Dieser Schritt schreibt sie).</translation>
    </message>
</context>
<context>
    <name>qnav::AllActionValuesChart</name>
    <message>
        <source>Q value</source>
        <translation>Q-Wert</translation>
    </message>
    <message>
        <source>All Q-values over steps (paper Fig. 10)</source>
        <translation>Alle Q-Werte über die Schritte (Paper Abb. 10)</translation>
    </message>
    <message>
        <source>Linear Q&apos;s weights over steps (Fig. 10 has a line per state; linear Q has features)</source>
        <translation>Gewichte von linear Q über die Schritte (Abb. 10 hat eine Linie je Zustand; linear Q hat Merkmale)</translation>
    </message>
    <message>
        <source>No table of Q-values (DQN learns a network)</source>
        <translation>Keine Tabelle von Q-Werten (DQN lernt ein Netz)</translation>
    </message>
    <message>
        <source>weight</source>
        <translation>Gewicht</translation>
    </message>
</context>
<context>
    <name>qnav::Autosave</name>
    <message>
        <source>&amp;Restore</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;Keep for later</source>
        <translation>&amp;Für später aufheben</translation>
    </message>
    <message>
        <source>&amp;Delete</source>
        <translation>&amp;Löschen</translation>
    </message>
    <message>
        <source>Keep for later leaves the copy in %1 and offers it again at the next start; only Delete removes it.</source>
        <translation>Für später aufheben lässt die Kopie in %1 und bietet sie beim nächsten Start wieder an; nur Löschen entfernt sie.</translation>
    </message>
    <message numerus="yes">
        <source>%n older session(s) stay in %1 as they are.</source>
        <translation>
            <numerusform>%n ältere Sitzung bleibt unverändert in %1.</numerusform>
            <numerusform>%n ältere Sitzungen bleiben unverändert in %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>%1

The copy stays in %2: QNav offers it again at the next start, and the folder can be sent with a report of the problem.</source>
        <translation>%1

Die Kopie bleibt in %2: QNav bietet sie beim nächsten Start wieder an, und der Ordner kann mit einer Beschreibung des Problems verschickt werden.</translation>
    </message>
    <message>
        <source>%1: not a QNav autosave</source>
        <translation>%1: keine automatische Sicherung von QNav</translation>
    </message>
    <message>
        <source>%1: /maze%2</source>
        <translation>%1: /maze%2</translation>
    </message>
    <message>
        <source>unsaved edits restored</source>
        <translation>ungespeicherte Änderungen wiederhergestellt</translation>
    </message>
    <message>
        <source>Restore the last session?</source>
        <translation>Letzte Sitzung wiederherstellen?</translation>
    </message>
    <message>
        <source>QNav did not close properly last time. Restore the session it saved at %1, with its run and any unsaved maze edits?</source>
        <translation>QNav wurde beim letzten Mal nicht ordnungsgemäß beendet. Die um %1 gesicherte Sitzung mit ihrem Lauf und allen ungespeicherten Änderungen am Labyrinth wiederherstellen?</translation>
    </message>
    <message>
        <source>Cannot restore the session</source>
        <translation>Die Sitzung lässt sich nicht wiederherstellen</translation>
    </message>
    <message numerus="yes">
        <source>Restored the session saved at %1: %n step(s)%2</source>
        <translation>
            <numerusform>Die um %1 gesicherte Sitzung wiederhergestellt: %n Schritt%2</numerusform>
            <numerusform>Die um %1 gesicherte Sitzung wiederhergestellt: %n Schritte%2</numerusform>
        </translation>
    </message>
    <message>
        <source>, unsaved maze edits</source>
        <translation>, ungespeicherte Änderungen am Labyrinth</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>qnav::ChartsPanel</name>
    <message>
        <source>All Q-values</source>
        <translation>Alle Q-Werte</translation>
    </message>
    <message>
        <source>Chosen states</source>
        <translation>Gewählte Zustände</translation>
    </message>
    <message>
        <source>Actions</source>
        <translation>Aktionen</translation>
    </message>
    <message>
        <source>Learning curve</source>
        <translation>Lernkurve</translation>
    </message>
    <message>
        <source>tau and reward</source>
        <translation>tau und Belohnung</translation>
    </message>
    <message>
        <source>States:</source>
        <translation>Zustände:</translation>
    </message>
    <message>
        <source>The step charts show part of the run; click (or right-click a chart) for the whole run</source>
        <translation>Die Diagramme über Schritte zeigen einen Teil des Laufs; ein Klick (oder ein Rechtsklick in ein Diagramm) zeigt den ganzen Lauf</translation>
    </message>
    <message>
        <source>Zoomed: steps %1 to %2 · whole run</source>
        <translation>Vergrößert: Schritte %1 bis %2 · ganzer Lauf</translation>
    </message>
    <message>
        <source>Features:</source>
        <translation>Merkmale:</translation>
    </message>
</context>
<context>
    <name>qnav::ChosenStatesChart</name>
    <message>
        <source>Q value</source>
        <translation>Q-Wert</translation>
    </message>
    <message>
        <source>Q-values of chosen states (paper Fig. 11)</source>
        <translation>Q-Werte gewählter Zustände (Paper Abb. 11)</translation>
    </message>
</context>
<context>
    <name>qnav::EditorTools</name>
    <message>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <source>x %1 mm, y %2 mm</source>
        <translation>x %1 mm, y %2 mm</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
</context>
<context>
    <name>qnav::ExperimentsMenu</name>
    <message>
        <source>E&amp;xperiments</source>
        <translation>E&amp;xperimente</translation>
    </message>
    <message>
        <source>&amp;Parameter sweep…</source>
        <translation>&amp;Parameterstudie…</translation>
    </message>
    <message>
        <source>A grid of parameter values times seeds, as qnav-cli sweep</source>
        <translation>Ein Raster aus Parameterwerten mal Startwerten, wie qnav-cli sweep</translation>
    </message>
    <message>
        <source>Sweep cell loaded: %1seed %2. Press Run (Space) to watch it.</source>
        <translation>Zelle der Parameterstudie geladen: %1Startwert %2. Drücken Sie Start (Leertaste), um sie anzusehen.</translation>
    </message>
</context>
<context>
    <name>qnav::FigureExportMenu</name>
    <message>
        <source>Save &amp;view as image</source>
        <translation>&amp;Ansicht als Bild speichern</translation>
    </message>
    <message>
        <source>Maze view…</source>
        <translation>Labyrinthansicht…</translation>
    </message>
    <message>
        <source>Save view as image</source>
        <translation>Ansicht als Bild speichern</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Export nicht möglich</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
</context>
<context>
    <name>qnav::HistoryChart</name>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
</context>
<context>
    <name>qnav::ImportDialog</name>
    <message>
        <source>Micromouse text maze (.txt)</source>
        <translation>Micromouse-Textlabyrinth (.txt)</translation>
    </message>
    <message>
        <source>256-byte binary maze (.maz)</source>
        <translation>256-Byte-Binärlabyrinth (.maz)</translation>
    </message>
    <message>
        <source>ARIA map, LINES section (.map)</source>
        <translation>ARIA-Karte, Abschnitt LINES (.map)</translation>
    </message>
    <message>
        <source>QNav maze (.json)</source>
        <translation>QNav-Labyrinth (.json)</translation>
    </message>
    <message>
        <source>Import maze</source>
        <translation>Labyrinth importieren</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Side of one grid cell. Micromouse cells are 180 mm; 900 mm gives the 330 x 279 mm AmigoBot room to turn between the walls.</source>
        <translation>Seitenlänge einer Rasterzelle. Micromouse-Zellen sind 180 mm groß; 900 mm geben dem 330 x 279 mm großen AmigoBot Platz zum Drehen zwischen den Wänden.</translation>
    </message>
    <message>
        <source>Cell size:</source>
        <translation>Zellgröße:</translation>
    </message>
    <message>
        <source>Multiplies the map&apos;s millimetres (1: the map&apos;s own size).</source>
        <translation>Multipliziert die Millimeter der Karte (1: die Originalgröße der Karte).</translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation>Skalierung:</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
</context>
<context>
    <name>qnav::LearningCurveChart</name>
    <message>
        <source>episode</source>
        <translation>Episode</translation>
    </message>
    <message>
        <source>steps in the episode</source>
        <translation>Schritte in der Episode</translation>
    </message>
    <message>
        <source>steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>escaped</source>
        <translation>entkommen</translation>
    </message>
    <message>
        <source>step limit</source>
        <translation>Schrittlimit</translation>
    </message>
    <message>
        <source>Learning curve: steps per episode</source>
        <translation>Lernkurve: Schritte pro Episode</translation>
    </message>
</context>
<context>
    <name>qnav::MainWindow</name>
    <message>
        <source>Ran %L1 s live (--run-seconds); paused. Space runs on.</source>
        <translation>%L1 s live gelaufen (--run-seconds); pausiert. Mit der Leertaste geht es weiter.</translation>
    </message>
    <message>
        <source>QNav — Q-learning robot navigation</source>
        <translation>QNav — Roboternavigation mit Q-Learning</translation>
    </message>
    <message>
        <source>QNav — %1</source>
        <translation>QNav — %1</translation>
    </message>
    <message>
        <source>Ctrl+Alt+S</source>
        <translation>Ctrl+Alt+S</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <source>Drag to replay the recorded steps: robot, cones and Q-table as they were</source>
        <translation>Ziehen, um die aufgezeichneten Schritte wiederzugeben: Roboter, Kegel und Q-Tabelle so, wie sie waren</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Back to the running simulation</source>
        <translation>Zurück zur laufenden Simulation</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Q(s, a): heat map, ★ greedy action, ▶ current state; P(a|s) under the current tau</source>
        <translation>Q(s, a): Heatmap, ★ gierige Aktion, ▶ aktueller Zustand; P(a|s) beim aktuellen tau</translation>
    </message>
    <message>
        <source>Q-table</source>
        <translation>Q-Tabelle</translation>
    </message>
    <message>
        <source>Reward tables</source>
        <translation>Belohnungstabellen</translation>
    </message>
    <message>
        <source>This step</source>
        <translation>Dieser Schritt</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open maze…</source>
        <translation>Labyrinth ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Open e&amp;xperiment…</source>
        <translation>E&amp;xperiment öffnen…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>&amp;Save experiment…</source>
        <translation>Experiment &amp;speichern…</translation>
    </message>
    <message>
        <source>Export &amp;steps.csv…</source>
        <translation>&amp;steps.csv exportieren…</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Export &amp;Q-table…</source>
        <translation>&amp;Q-Tabelle exportieren…</translation>
    </message>
    <message>
        <source>&amp;Import Q-table…</source>
        <translation>Q-Tabelle &amp;importieren…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Ausführen</translation>
    </message>
    <message>
        <source>&amp;Run / Pause</source>
        <translation>&amp;Start / Pause</translation>
    </message>
    <message>
        <source>&amp;Step one decision</source>
        <translation>Einen &amp;Schritt (eine Entscheidung)</translation>
    </message>
    <message>
        <source>Replay the &amp;previous step</source>
        <translation>&amp;Vorherigen Schritt wiedergeben</translation>
    </message>
    <message>
        <source>Replay the ne&amp;xt step</source>
        <translation>&amp;Nächsten Schritt wiedergeben</translation>
    </message>
    <message>
        <source>Reset &amp;episode</source>
        <translation>&amp;Episode zurücksetzen</translation>
    </message>
    <message>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <source>Reset &amp;learning (clear the Q-table)</source>
        <translation>&amp;Lernen zurücksetzen (Q-Tabelle leeren)</translation>
    </message>
    <message>
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <source>&amp;Faster</source>
        <translation>Schn&amp;eller</translation>
    </message>
    <message>
        <source>S&amp;lower</source>
        <translation>&amp;Langsamer</translation>
    </message>
    <message>
        <source>&amp;Pause when the episodes are done</source>
        <translation>&amp;Pausieren, wenn die Episoden fertig sind</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Fit maze</source>
        <translation>Labyrinth &amp;einpassen</translation>
    </message>
    <message>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Trail (coloured by time)</source>
        <translation>&amp;Spur (nach Zeit eingefärbt)</translation>
    </message>
    <message>
        <source>Sonar &amp;cones</source>
        <translation>Sonar&amp;kegel</translation>
    </message>
    <message>
        <source>Sonar r&amp;ays and hits</source>
        <translation>Sonar&amp;strahlen und Treffer</translation>
    </message>
    <message>
        <source>Sub-health and protection &amp;rings</source>
        <translation>Subgesund- und Schutz&amp;ringe</translation>
    </message>
    <message>
        <source>&amp;Grid (0.5 m)</source>
        <translation>&amp;Raster (0,5 m)</translation>
    </message>
    <message>
        <source>&amp;Presentation mode</source>
        <translation>&amp;Präsentationsmodus</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;About QNav</source>
        <translation>Über &amp;QNav</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <source> Speed </source>
        <translation> Geschwindigkeit </translation>
    </message>
    <message>
        <source>From slower than the real AmigoBot to as fast as possible</source>
        <translation>Von langsamer als der echte AmigoBot bis so schnell wie möglich</translation>
    </message>
    <message>
        <source>&lt;table cellspacing=6&gt;%1&lt;/table&gt;&lt;p&gt;Space, N and the arrow keys work whenever no text is being typed; Enter or Esc in a field gives them back.&lt;/p&gt;</source>
        <translation>&lt;table cellspacing=6&gt;%1&lt;/table&gt;&lt;p&gt;Leertaste, N und die Pfeiltasten funktionieren, solange kein Text eingegeben wird; Enter oder Esc in einem Feld gibt sie wieder frei.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>About QNav</source>
        <translation>Über QNav</translation>
    </message>
    <message>
        <source>&lt;h3&gt;QNav %1&lt;/h3&gt;&lt;p&gt;A teaching lab for reinforcement learning in robot navigation. It reimplements &lt;i&gt;A Reinforcement Learning Based Robotic Navigation System&lt;/i&gt;: an AmigoBot with sonar learns by Q-learning, with no map, to drive out of a spiral maze.&lt;/p&gt;&lt;p&gt;Reimplemented paper: &lt;i&gt;A Reinforcement Learning Based Robotic Navigation System&lt;/i&gt; (cite it, not QNav, for the method).&lt;/p&gt;&lt;p&gt;States are the ranks of the left, right and front sonar distances; rewards come from the paper&apos;s health and sub-health tables (Figs. 5 and 6); actions are L, R (15°) and F (100 mm), with a protective backward move below 170 mm.&lt;/p&gt;&lt;p&gt;Physics: Box2D. Charts: Qt Charts.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;QNav %1&lt;/h3&gt;&lt;p&gt;Ein Lehrlabor für Reinforcement Learning in der Roboternavigation. Es implementiert &lt;i&gt;A Reinforcement Learning Based Robotic Navigation System&lt;/i&gt; neu: Ein AmigoBot mit Sonar lernt per Q-Learning ohne Karte, aus einem spiralförmigen Labyrinth herauszufahren.&lt;/p&gt;&lt;p&gt;Neu implementiertes Paper: &lt;i&gt;A Reinforcement Learning Based Robotic Navigation System&lt;/i&gt; (zitieren Sie für die Methode dieses, nicht QNav).&lt;/p&gt;&lt;p&gt;Zustände sind die Ränge der linken, rechten und vorderen Sonarabstände; Belohnungen stammen aus der Gesund- und der Subgesund-Tabelle des Papers (Abb. 5 und 6); Aktionen sind L, R (15°) und F (100 mm), mit einer schützenden Rückwärtsbewegung unter 170 mm.&lt;/p&gt;&lt;p&gt;Physik: Box2D. Diagramme: Qt Charts.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Greedy action and Q-&amp;values on the robot</source>
        <translation>Gierige Aktion und &amp;Q-Werte am Roboter</translation>
    </message>
    <message>
        <source>G</source>
        <translation>G</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Szenario</translation>
    </message>
    <message>
        <source>Ctrl+Q</source>
        <translation>Ctrl+Q</translation>
    </message>
    <message>
        <source>Weights (linear Q)</source>
        <translation>Gewichte (linear Q)</translation>
    </message>
    <message>
        <source>Network Q (DQN)</source>
        <translation>Netz-Q (DQN)</translation>
    </message>
    <message>
        <source>&amp;Map of places</source>
        <translation>&amp;Ortskarte</translation>
    </message>
    <message>
        <source>&amp;Off</source>
        <translation>&amp;Aus</translation>
    </message>
    <message>
        <source>What the robot can &amp;tell apart (its state at each place)</source>
        <translation>Was der Roboter &amp;unterscheiden kann (sein Zustand an jedem Ort)</translation>
    </message>
    <message>
        <source>&amp;Greedy action and its value at each place</source>
        <translation>&amp;Gierige Aktion und ihr Wert an jedem Ort</translation>
    </message>
    <message>
        <source>At the robot&apos;s &amp;heading</source>
        <translation>In &amp;Fahrtrichtung des Roboters</translation>
    </message>
    <message>
        <source>Facing &amp;east (0°)</source>
        <translation>Nach &amp;Osten (0°)</translation>
    </message>
    <message>
        <source>Facing &amp;north (90°)</source>
        <translation>Nach &amp;Norden (90°)</translation>
    </message>
    <message>
        <source>Facing &amp;west (180°)</source>
        <translation>Nach &amp;Westen (180°)</translation>
    </message>
    <message>
        <source>Facing &amp;south (270°)</source>
        <translation>Nach &amp;Süden (270°)</translation>
    </message>
</context>
<context>
    <name>qnav::MazeEditor</name>
    <message>
        <source>&lt;opened maze&gt;</source>
        <translation>&lt;geöffnetes Labyrinth&gt;</translation>
    </message>
    <message>
        <source>Maze item</source>
        <translation>Labyrinth-Element</translation>
    </message>
    <message>
        <source>Maze problems</source>
        <translation>Probleme im Labyrinth</translation>
    </message>
    <message>
        <source>Undo history</source>
        <translation>Rückgängig-Verlauf</translation>
    </message>
    <message>
        <source>Edit maze</source>
        <translation>Labyrinth bearbeiten</translation>
    </message>
    <message>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <source>Edit the maze: draw walls, boxes, cones, the start and the exit (Ctrl+Shift+E)</source>
        <translation>Labyrinth bearbeiten: Wände, Kisten, Kegel, Start und Ausgang zeichnen (Strg+Umschalt+E)</translation>
    </message>
    <message>
        <source>&amp;New maze</source>
        <translation>&amp;Neues Labyrinth</translation>
    </message>
    <message>
        <source>New from &amp;template…</source>
        <translation>Neu aus &amp;Vorlage…</translation>
    </message>
    <message>
        <source>&amp;Import maze…</source>
        <translation>Labyrinth &amp;importieren…</translation>
    </message>
    <message>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <source>Save &amp;maze</source>
        <translation>&amp;Labyrinth speichern</translation>
    </message>
    <message>
        <source>Ctrl+Alt+S</source>
        <translation>Ctrl+Alt+S</translation>
    </message>
    <message>
        <source>Save maze &amp;as…</source>
        <translation>Labyrinth speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Maze editor</source>
        <translation>Labyrinth-Editor</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>Auswählen</translation>
    </message>
    <message>
        <source>Wall</source>
        <translation>Wand</translation>
    </message>
    <message>
        <source>Box</source>
        <translation>Kiste</translation>
    </message>
    <message>
        <source>Cone</source>
        <translation>Kegel</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Exit</source>
        <translation>Ausgang</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <source>Snap to grid</source>
        <translation>Am Raster ausrichten</translation>
    </message>
    <message>
        <source> mm grid</source>
        <translation> mm-Raster</translation>
    </message>
    <message>
        <source>cone r </source>
        <translation>Kegel r </translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Edit mode: draw with the tools; Run or Edit maze again applies the maze</source>
        <translation>Bearbeitungsmodus: Mit den Werkzeugen zeichnen; „Start“ oder erneut „Labyrinth bearbeiten“ übernimmt das Labyrinth</translation>
    </message>
    <message>
        <source>The edited maze has errors; the simulation keeps the previous maze</source>
        <translation>Das bearbeitete Labyrinth enthält Fehler; die Simulation behält das vorherige Labyrinth</translation>
    </message>
    <message>
        <source>Episode restarts on the edited maze; the Q-table was cleared (its encoding changed)</source>
        <translation>Die Episode beginnt neu im bearbeiteten Labyrinth; die Q-Tabelle wurde geleert (ihre Kodierung hat sich geändert)</translation>
    </message>
    <message>
        <source>Cannot use the maze</source>
        <translation>Labyrinth kann nicht verwendet werden</translation>
    </message>
    <message numerus="yes">
        <source>the maze has %n error(s): %1</source>
        <translation>
            <numerusform>das Labyrinth hat %n Fehler: %1</numerusform>
            <numerusform>das Labyrinth hat %n Fehler: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>untitled maze</source>
        <translation>unbenanntes Labyrinth</translation>
    </message>
    <message>
        <source>QNav — %1%2[*]</source>
        <translation>QNav — %1%2[*]</translation>
    </message>
    <message>
        <source> (editing)</source>
        <translation> (Bearbeitung)</translation>
    </message>
    <message>
        <source>Unsaved maze</source>
        <translation>Nicht gespeichertes Labyrinth</translation>
    </message>
    <message>
        <source>The maze has unsaved changes. Save them first?</source>
        <translation>Das Labyrinth hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>New maze</source>
        <translation>Neues Labyrinth</translation>
    </message>
    <message>
        <source>new from template: %1</source>
        <translation>neu aus Vorlage: %1</translation>
    </message>
    <message>
        <source>Cannot make the maze</source>
        <translation>Labyrinth kann nicht erstellt werden</translation>
    </message>
    <message>
        <source>import %1</source>
        <translation>%1 importieren</translation>
    </message>
    <message numerus="yes">
        <source>Imported %1 (%n warning(s); Save maze as… writes it as a QNav maze)</source>
        <translation>
            <numerusform>%1 importiert (%n Warnung; „Labyrinth speichern unter…“ schreibt es als QNav-Labyrinth)</numerusform>
            <numerusform>%1 importiert (%n Warnungen; „Labyrinth speichern unter…“ schreibt es als QNav-Labyrinth)</numerusform>
        </translation>
    </message>
    <message>
        <source>Import maze</source>
        <translation>Labyrinth importieren</translation>
    </message>
    <message>
        <source>Mazes of other formats (*.txt *.maz *.map *.json);;Micromouse text mazes (*.txt);;Binary micromouse mazes (*.maz);;ARIA maps (*.map);;QNav mazes (*.json);;All files (*)</source>
        <translation>Labyrinthe anderer Formate (*.txt *.maz *.map *.json);;Micromouse-Textlabyrinthe (*.txt);;Binäre Micromouse-Labyrinthe (*.maz);;ARIA-Karten (*.map);;QNav-Labyrinthe (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot import the maze</source>
        <translation>Labyrinth kann nicht importiert werden</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Cannot save the maze</source>
        <translation>Labyrinth kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Save maze</source>
        <translation>Labyrinth speichern</translation>
    </message>
    <message>
        <source>QNav maze (*.json)</source>
        <translation>QNav-Labyrinth (*.json)</translation>
    </message>
    <message>
        <source>maze name</source>
        <translation>Name des Labyrinths</translation>
    </message>
    <message>
        <source>The maze&apos;s name, shown in the title and on exported figures</source>
        <translation>Der Name des Labyrinths, im Fenstertitel und auf exportierten Abbildungen</translation>
    </message>
    <message>
        <source>rename the maze</source>
        <translation>Labyrinth umbenennen</translation>
    </message>
    <message>
        <source>%1 is one of the mazes that come with QNav, a template: save your maze under another name or folder.</source>
        <translation>%1 ist eines der Labyrinthe, die mit QNav kommen, eine Vorlage: Speichern Sie Ihr Labyrinth unter einem anderen Namen oder in einem anderen Ordner.</translation>
    </message>
    <message>
        <source>maze</source>
        <translation>Labyrinth</translation>
    </message>
</context>
<context>
    <name>qnav::MazeScene</name>
    <message>
        <source>Exit region: the episode ends when the robot&apos;s centre enters it</source>
        <translation>Ausgangsbereich: Die Episode endet, wenn der Mittelpunkt des Roboters ihn erreicht</translation>
    </message>
    <message>
        <source>Start pose</source>
        <translation>Startpose</translation>
    </message>
</context>
<context>
    <name>qnav::ParameterSweepDialog</name>
    <message>
        <source>Parameter sweep</source>
        <translation>Parameterstudie</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Schlüssel</translation>
    </message>
    <message>
        <source>Values: A:B:STEP (inclusive) or v1,v2,...</source>
        <translation>Werte: A:B:STEP (inklusive) oder v1,v2,...</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>Axis %1</source>
        <translation>Achse %1</translation>
    </message>
    <message>
        <source>Seeds</source>
        <translation>Startwerte</translation>
    </message>
    <message>
        <source>Escape rate</source>
        <translation>Fluchtquote</translation>
    </message>
    <message>
        <source>Median steps to exit</source>
        <translation>Median der Schritte bis zum Ausgang</translation>
    </message>
    <message>
        <source>That cell is not finished yet.</source>
        <translation>Diese Zelle ist noch nicht fertig.</translation>
    </message>
    <message>
        <source>Choose the keys and values, then Start.</source>
        <translation>Wählen Sie die Schlüssel und Werte und dann „Start“.</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Start</translation>
    </message>
    <message>
        <source>&amp;Cancel run</source>
        <translation>Lauf &amp;abbrechen</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>&amp;Exportieren…</translation>
    </message>
    <message>
        <source>The files of qnav-cli sweep: CSV, JSON, PNG and SVG heat maps</source>
        <translation>Die Dateien von qnav-cli sweep: CSV, JSON sowie Heatmaps als PNG und SVG</translation>
    </message>
    <message>
        <source>C&amp;lose</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Anzeigen</translation>
    </message>
    <message>
        <source>A sweep is running: cancel it first.</source>
        <translation>Eine Parameterstudie läuft: Brechen Sie sie zuerst ab.</translation>
    </message>
    <message>
        <source>Axis %1: %2</source>
        <translation>Achse %1: %2</translation>
    </message>
    <message>
        <source>Keys: %1</source>
        <translation>Schlüssel: %1</translation>
    </message>
    <message>
        <source>Seeds: %1</source>
        <translation>Startwerte: %1</translation>
    </message>
    <message>
        <source>Seeds: %1 runs is more than %2; the command line takes that (with --yes)</source>
        <translation>Startwerte: %1 Läufe sind mehr als %2; die Kommandozeile akzeptiert das (mit --yes)</translation>
    </message>
    <message>
        <source>Cannot start the sweep</source>
        <translation>Parameterstudie kann nicht gestartet werden</translation>
    </message>
    <message>
        <source>Done: %1 runs in %2. Click a cell to watch a typical run of it.</source>
        <translation>Fertig: %1 Läufe in %2. Klicken Sie auf eine Zelle, um einen typischen Lauf davon anzusehen.</translation>
    </message>
    <message>
        <source>Cancelled after %1 of %2 runs; the finished cells stay.</source>
        <translation>Abgebrochen nach %1 von %2 Läufen; die fertigen Zellen bleiben erhalten.</translation>
    </message>
    <message>
        <source>%1 of %2 runs, %3; ETA %4</source>
        <translation>%1 von %2 Läufen, %3; voraussichtlich %4</translation>
    </message>
    <message>
        <source>The sweep is not finished: run it to the end first.</source>
        <translation>Die Parameterstudie ist nicht fertig: Lassen Sie sie zuerst bis zum Ende laufen.</translation>
    </message>
    <message>
        <source>Export the sweep into</source>
        <translation>Parameterstudie exportieren nach</translation>
    </message>
    <message>
        <source>Cannot export the sweep</source>
        <translation>Parameterstudie kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Wrote sweep.csv, cells.csv, summary.json and the heat maps into %1</source>
        <translation>sweep.csv, cells.csv, summary.json und die Heatmaps in %1 geschrieben</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message numerus="yes">
        <source>Every cell runs every seed with the window&apos;s other parameters (%n episode(s) of at most %1 steps); the heat maps use episode 1.</source>
        <translation>
            <numerusform>Jede Zelle läuft mit jedem Startwert und den übrigen Parametern des Fensters (%n Episode mit höchstens %1 Schritten); die Heatmaps verwenden Episode 1.</numerusform>
            <numerusform>Jede Zelle läuft mit jedem Startwert und den übrigen Parametern des Fensters (%n Episoden mit höchstens %1 Schritten); die Heatmaps verwenden Episode 1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>qnav::ParametersPanel</name>
    <message>
        <source>one of %1</source>
        <translation>einer von %1</translation>
    </message>
    <message>
        <source>on or off</source>
        <translation>ein oder aus</translation>
    </message>
    <message>
        <source>a whole number from %1</source>
        <translation>eine ganze Zahl ab %1</translation>
    </message>
    <message>
        <source>a whole number from %1 to %2%3</source>
        <translation>eine ganze Zahl von %1 bis %2%3</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 bis %2</translation>
    </message>
    <message>
        <source>from %1, below %2</source>
        <translation>ab %1, unter %2</translation>
    </message>
    <message>
        <source>above %1, up to %2</source>
        <translation>über %1, bis %2</translation>
    </message>
    <message>
        <source>above %1, below %2</source>
        <translation>über %1, unter %2</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>Voreinstellung:</translation>
    </message>
    <message>
        <source>%1 (&lt;tt&gt;%2&lt;/tt&gt;)</source>
        <translation>%1 (&lt;tt&gt;%2&lt;/tt&gt;)</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>benutzerdefiniert</translation>
    </message>
    <message>
        <source>Replace every parameter by a named set (defaults plus the preset&apos;s settings); &quot;custom&quot; when the parameters match no preset</source>
        <translation>Ersetzt alle Parameter durch einen benannten Satz (Standardwerte plus die Einstellungen der Voreinstellung); „benutzerdefiniert“, wenn die Parameter keiner Voreinstellung entsprechen</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>%1 acts from the next episode   %2 acts after Reset learning</source>
        <translation>%1 wirkt ab der nächsten Episode   %2 wirkt nach „Lernen zurücksetzen“</translation>
    </message>
    <message>
        <source>Reset learning</source>
        <translation>Lernen zurücksetzen</translation>
    </message>
    <message>
        <source>Range: %1</source>
        <translation>Bereich: %1</translation>
    </message>
    <message>
        <source>Acts %1.</source>
        <translation>Wirkt %1.</translation>
    </message>
    <message>
        <source>%1 %2: from the next episode.</source>
        <translation>%1 %2: ab der nächsten Episode.</translation>
    </message>
    <message>
        <source>%1 %2: after Reset learning.</source>
        <translation>%1 %2: nach „Lernen zurücksetzen“.</translation>
    </message>
</context>
<context>
    <name>qnav::PropertyPanel</name>
    <message>
        <source>from x</source>
        <translation>von x</translation>
    </message>
    <message>
        <source>from y</source>
        <translation>von y</translation>
    </message>
    <message>
        <source>to x</source>
        <translation>bis x</translation>
    </message>
    <message>
        <source>to y</source>
        <translation>bis y</translation>
    </message>
    <message>
        <source>centre x</source>
        <translation>Mitte x</translation>
    </message>
    <message>
        <source>centre y</source>
        <translation>Mitte y</translation>
    </message>
    <message>
        <source>width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>heading</source>
        <translation>Ausrichtung</translation>
    </message>
    <message>
        <source>min x</source>
        <translation>min x</translation>
    </message>
    <message>
        <source>min y</source>
        <translation>min y</translation>
    </message>
    <message>
        <source>max x</source>
        <translation>max x</translation>
    </message>
    <message>
        <source>max y</source>
        <translation>max y</translation>
    </message>
    <message>
        <source>Select one item to edit its numbers.</source>
        <translation>Wählen Sie ein Element aus, um seine Zahlen zu bearbeiten.</translation>
    </message>
    <message>
        <source>%1 selected</source>
        <translation>%1 ausgewählt</translation>
    </message>
</context>
<context>
    <name>qnav::RewardTableModel</name>
    <message>
        <source>The paper&apos;s value</source>
        <translation>Wert aus dem Paper</translation>
    </message>
    <message>
        <source>Edited (the paper: %L1)</source>
        <translation>Bearbeitet (im Paper: %L1)</translation>
    </message>
</context>
<context>
    <name>qnav::RewardTablesPanel</name>
    <message>
        <source>Health (Fig. 5)</source>
        <translation>Gesund (Abb. 5)</translation>
    </message>
    <message>
        <source>Sub-health (Fig. 6)</source>
        <translation>Subgesund (Abb. 6)</translation>
    </message>
    <message>
        <source>Restore the paper&apos;s values</source>
        <translation>Werte aus dem Paper wiederherstellen</translation>
    </message>
</context>
<context>
    <name>qnav::RunPresenter</name>
    <message>
        <source>◀◀ Replaying step %1</source>
        <translation>◀◀ Wiedergabe von Schritt %1</translation>
    </message>
    <message>
        <source>▶ Running, %1</source>
        <translation>▶ Läuft, %1</translation>
    </message>
    <message>
        <source>‖ Paused</source>
        <translation>‖ Pausiert</translation>
    </message>
    <message>
        <source>&lt;i&gt;Episode %1: no decision yet. The robot senses at its start (state %2). Press Run (Space) or Step (N).&lt;/i&gt;</source>
        <translation>&lt;i&gt;Episode %1: noch keine Entscheidung. Der Roboter misst an seinem Start (Zustand %2). Drücken Sie Start (Leertaste) oder Schritt (N).&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Replaying step %1 of %2 (episode %3 · step %4) · τ %L5 · state %6 · action %7 · reward %L8 — Left/Right step, Live returns</source>
        <translation>Wiedergabe von Schritt %1 von %2 (Episode %3 · Schritt %4) · τ %L5 · Zustand %6 · Aktion %7 · Belohnung %L8 — Links/Rechts: Schritt, Live kehrt zurück</translation>
    </message>
    <message>
        <source>Episode %1 · step %2 · τ %L3</source>
        <translation>Episode %1 · Schritt %2 · τ %L3</translation>
    </message>
    <message>
        <source> · state %1</source>
        <translation> · Zustand %1</translation>
    </message>
    <message>
        <source> · last %1 · reward %L2</source>
        <translation> · zuletzt %1 · Belohnung %L2</translation>
    </message>
    <message>
        <source> · escapes %1</source>
        <translation> · Fluchten %1</translation>
    </message>
    <message>
        <source> · %1 decisions/s</source>
        <translation> · %1 Entscheidungen/s</translation>
    </message>
    <message>
        <source>&lt;i&gt;Step %1 cannot be re-created here (the run was restored without the steps before it).&lt;/i&gt;</source>
        <translation>&lt;i&gt;Schritt %1 kann hier nicht wiederhergestellt werden (der Lauf wurde ohne die vorherigen Schritte wiederhergestellt).&lt;/i&gt;</translation>
    </message>
    <message>
        <source>&lt;p style=&quot;background:#ffe0b0&quot;&gt;&lt;b&gt;Replaying&lt;/b&gt; step %1 of the run&lt;/p&gt;</source>
        <translation>&lt;p style=&quot;background:#ffe0b0&quot;&gt;&lt;b&gt;Wiedergabe&lt;/b&gt; von Schritt %1 des Laufs&lt;/p&gt;</translation>
    </message>
    <message>
        <source>DQN has no table: Q(o, a) is the network&apos;s output for the observation o the robot sees</source>
        <translation>DQN hat keine Tabelle: Q(o, a) ist die Ausgabe des Netzes für die Beobachtung o, die der Roboter sieht</translation>
    </message>
    <message>
        <source>State %1 here; Q(L) %2, Q(R) %3, Q(F) %4: greedy %5</source>
        <translation>Hier Zustand %1; Q(L) %2, Q(R) %3, Q(F) %4: gierig %5</translation>
    </message>
    <message>
        <source>Q at this observation</source>
        <translation>Q bei dieser Beobachtung</translation>
    </message>
    <message>
        <source>DQN has no table: Q(o, a) is the network&apos;s output, as it is now, for the observation o of the replayed step</source>
        <translation>DQN hat keine Tabelle: Q(o, a) ist die Ausgabe des Netzes, wie es jetzt ist, für die Beobachtung o des wiedergegebenen Schritts</translation>
    </message>
</context>
<context>
    <name>qnav::RunTimeline</name>
    <message>
        <source>step %1 / %2</source>
        <translation>Schritt %1 / %2</translation>
    </message>
    <message>
        <source>live · %1 steps</source>
        <translation>live · %1 Schritte</translation>
    </message>
    <message>
        <source>Left the replay of step %1: back to live, running</source>
        <translation>Wiedergabe von Schritt %1 verlassen: zurück zu Live, läuft</translation>
    </message>
    <message>
        <source>That was the last recorded step: back to live; N makes the next decision</source>
        <translation>Das war der letzte aufgezeichnete Schritt: zurück zu Live; N trifft die nächste Entscheidung</translation>
    </message>
</context>
<context>
    <name>qnav::ScenarioPanel</name>
    <message>
        <source>Show %1</source>
        <translation>%1 zeigen</translation>
    </message>
    <message>
        <source>Press Run (Space) to start. The same from the command line: &lt;tt&gt;qnav-cli run --maze mazes/%1 --preset %2&lt;/tt&gt;</source>
        <translation>Start mit Start / Pause (Leertaste). Dasselbe auf der Kommandozeile: &lt;tt&gt;qnav-cli run --maze mazes/%1 --preset %2&lt;/tt&gt;</translation>
    </message>
    <message>
        <source>No scenario loaded</source>
        <translation>Kein Szenario geladen</translation>
    </message>
    <message>
        <source>Choose one from the Scenarios menu: it loads a maze and parameters, and this panel keeps what to watch for beside the run.</source>
        <translation>Wählen Sie eines im Menü Szenarien: Es lädt ein Labyrinth und Parameter, und dieses Feld zeigt neben dem Lauf, worauf zu achten ist.</translation>
    </message>
    <message>
        <source>Steps: %1</source>
        <translation>Schritte: %1</translation>
    </message>
    <message>
        <source>Episodes escaped: %1 of %2</source>
        <translation>Episoden entkommen: %1 von %2</translation>
    </message>
    <message>
        <source>Collisions: %1</source>
        <translation>Kollisionen: %1</translation>
    </message>
    <message>
        <source>Backward moves: %1 up to step 150, %2 after</source>
        <translation>Rückwärtszüge: %1 bis Schritt 150, %2 danach</translation>
    </message>
    <message>
        <source>L-R alternations: %1 % of consecutive steps</source>
        <translation>L-R-Wechsel: %1 % der aufeinanderfolgenden Schritte</translation>
    </message>
    <message>
        <source>Turns (L or R): %1 % of steps</source>
        <translation>Drehungen (L oder R): %1 % der Schritte</translation>
    </message>
    <message>
        <source>&lt;b&gt;This run so far&lt;/b&gt;</source>
        <translation>&lt;b&gt;Dieser Lauf bisher&lt;/b&gt;</translation>
    </message>
</context>
<context>
    <name>qnav::SessionFiles</name>
    <message>
        <source>Opening %1 was cancelled</source>
        <translation>Das Öffnen von %1 wurde abgebrochen</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the session is as it was</source>
        <translation>Das Öffnen von %1 wurde abgebrochen; die Sitzung ist unverändert</translation>
    </message>
    <message numerus="yes">
        <source>Re-creating the %Ln step(s) of %1...</source>
        <translation>
            <numerusform>Der %Ln Schritt von %1 wird neu berechnet …</numerusform>
            <numerusform>Die %Ln Schritte von %1 werden neu berechnet …</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Opening the experiment</source>
        <translation>Experiment wird geöffnet</translation>
    </message>
    <message>
        <source>The reopened run&apos;s history stays in memory: %1</source>
        <translation>Der Verlauf des geöffneten Laufs bleibt im Arbeitsspeicher: %1</translation>
    </message>
    <message>
        <source>Unsaved run</source>
        <translation>Nicht gespeicherter Lauf</translation>
    </message>
    <message numerus="yes">
        <source>The run of %n step(s) has changes that are not saved. Save the experiment first, or discard the run?</source>
        <translation>
            <numerusform>Der Lauf mit %n Schritt hat nicht gespeicherte Änderungen. Zuerst das Experiment speichern oder den Lauf verwerfen?</numerusform>
            <numerusform>Der Lauf mit %n Schritten hat nicht gespeicherte Änderungen. Zuerst das Experiment speichern oder den Lauf verwerfen?</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open the maze</source>
        <translation>Labyrinth kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Cannot open the experiment</source>
        <translation>Experiment kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Opened experiment %1</source>
        <translation>Experiment %1 geöffnet</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Speichern nicht möglich</translation>
    </message>
    <message>
        <source>Saved experiment %1</source>
        <translation>Experiment %1 gespeichert</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Exportieren nicht möglich</translation>
    </message>
    <message>
        <source>Wrote %1 steps to %2</source>
        <translation>%1 Schritte nach %2 geschrieben</translation>
    </message>
    <message>
        <source>Wrote the Q-table to %1</source>
        <translation>Q-Tabelle nach %1 geschrieben</translation>
    </message>
    <message>
        <source>Cannot import the Q-table</source>
        <translation>Q-Tabelle kann nicht importiert werden</translation>
    </message>
    <message>
        <source>Imported the Q-table from %1; learning continues from it</source>
        <translation>Q-Tabelle aus %1 importiert; das Lernen wird damit fortgesetzt</translation>
    </message>
    <message>
        <source>Open maze</source>
        <translation>Labyrinth öffnen</translation>
    </message>
    <message>
        <source>QNav mazes (*.json);;All files (*)</source>
        <translation>QNav-Labyrinthe (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open experiment</source>
        <translation>Experiment öffnen</translation>
    </message>
    <message>
        <source>QNav experiments (*.json)</source>
        <translation>QNav-Experimente (*.json)</translation>
    </message>
    <message>
        <source>Save experiment</source>
        <translation>Experiment speichern</translation>
    </message>
    <message>
        <source>Export steps.csv</source>
        <translation>steps.csv exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export Q-table</source>
        <translation>Q-Tabelle exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv);;JSON (*.json)</source>
        <translation>CSV (*.csv);;JSON (*.json)</translation>
    </message>
    <message>
        <source>Import Q-table</source>
        <translation>Q-Tabelle importieren</translation>
    </message>
    <message>
        <source>Q-tables (*.csv *.json)</source>
        <translation>Q-Tabellen (*.csv *.json)</translation>
    </message>
    <message>
        <source>Opened experiment %1 at step %2</source>
        <translation>Experiment %1 bei Schritt %2 geöffnet</translation>
    </message>
    <message>
        <source>This run learns with dqn, a neural network with no table of values; save the experiment to keep the network.</source>
        <translation>Dieser Lauf lernt mit dqn, einem neuronalen Netz ohne Wertetabelle; speichern Sie das Experiment, um das Netz zu behalten.</translation>
    </message>
    <message>
        <source>This run learns with %1, whose values are not a Q-table of states; choose a tabular learner and Reset learning to import one.</source>
        <translation>Dieser Lauf lernt mit %1, dessen Werte keine Q-Tabelle von Zuständen sind; wählen Sie einen tabellarischen Lerner und Lernen zurücksetzen, um eine zu importieren.</translation>
    </message>
</context>
<context>
    <name>qnav::SimulationController</name>
    <message>
        <source>as fast as possible</source>
        <translation>so schnell wie möglich</translation>
    </message>
    <message>
        <source>Episode restarts on the edited maze; the Q-table is kept (Reset learning clears it)</source>
        <translation>Die Episode beginnt neu im bearbeiteten Labyrinth; die Q-Tabelle bleibt erhalten („Lernen zurücksetzen“ leert sie)</translation>
    </message>
    <message>
        <source>Cannot run: %1</source>
        <translation>Start nicht möglich: %1</translation>
    </message>
    <message>
        <source>Cannot step: %1</source>
        <translation>Schritt nicht möglich: %1</translation>
    </message>
    <message>
        <source>Episode %1: escaped in %2 steps.</source>
        <translation>Episode %1: in %2 Schritten entkommen.</translation>
    </message>
    <message>
        <source>Episode %1: step limit reached (%2 steps).</source>
        <translation>Episode %1: Schrittlimit erreicht (%2 Schritte).</translation>
    </message>
    <message>
        <source>Episode %1 begins at the next step.</source>
        <translation>Episode %1 beginnt beim nächsten Schritt.</translation>
    </message>
    <message>
        <source>%L1× real time</source>
        <translation>%L1× Echtzeit</translation>
    </message>
    <message numerus="yes">
        <source>All %n episode(s) done; paused. Space runs episode %1.</source>
        <translation>
            <numerusform>%n Episode fertig; pausiert. Die Leertaste startet Episode %1.</numerusform>
            <numerusform>Alle %n Episoden fertig; pausiert. Die Leertaste startet Episode %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>The run&apos;s history stays in memory: %1</source>
        <translation>Der Verlauf des Laufs bleibt im Arbeitsspeicher: %1</translation>
    </message>
    <message>
        <source>the run&apos;s history is full (%L1 steps): save the experiment, or Reset learning to start afresh</source>
        <translation>der Verlauf des Laufs ist voll (%L1 Schritte): Experiment speichern oder mit Lernen zurücksetzen neu beginnen</translation>
    </message>
    <message>
        <source>Paused: %1</source>
        <translation>Angehalten: %1</translation>
    </message>
</context>
<context>
    <name>qnav::StepRangeChartView</name>
    <message>
        <source>Drag across the plot to zoom into those steps; right-click or double-click for the whole run.</source>
        <translation>Ziehen Sie über das Diagramm, um in diese Schritte zu zoomen; Rechtsklick oder Doppelklick zeigt den ganzen Lauf.</translation>
    </message>
</context>
<context>
    <name>qnav::SweepHeatMapView</name>
    <message>
        <source>Click a cell to watch a typical run of it in the main window</source>
        <translation>Klicken Sie auf eine Zelle, um einen typischen Lauf davon im Hauptfenster anzusehen</translation>
    </message>
</context>
<context>
    <name>qnav::TauRewardChart</name>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>tau</source>
        <translation>tau</translation>
    </message>
    <message>
        <source>reward</source>
        <translation>Belohnung</translation>
    </message>
    <message>
        <source>tau (temperature)</source>
        <translation>tau (Temperatur)</translation>
    </message>
    <message>
        <source>Temperature tau and reward over steps</source>
        <translation>Temperatur tau und Belohnung über die Schritte</translation>
    </message>
</context>
<context>
    <name>qnav::TemplateDialog</name>
    <message>
        <source>New maze from template</source>
        <translation>Neues Labyrinth aus Vorlage</translation>
    </message>
    <message>
        <source>Empty room</source>
        <translation>Leerer Raum</translation>
    </message>
    <message>
        <source>Spiral</source>
        <translation>Spirale</translation>
    </message>
    <message>
        <source>Corridor with turns</source>
        <translation>Korridor mit Kurven</translation>
    </message>
    <message>
        <source>Random grid maze</source>
        <translation>Zufälliges Rasterlabyrinth</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Doorway</source>
        <translation>Durchgang</translation>
    </message>
    <message>
        <source>Turns</source>
        <translation>Kurven</translation>
    </message>
    <message>
        <source>Corridor width</source>
        <translation>Korridorbreite</translation>
    </message>
    <message>
        <source>Clockwise</source>
        <translation>Im Uhrzeigersinn</translation>
    </message>
    <message>
        <source>Walls</source>
        <translation>Wände</translation>
    </message>
    <message>
        <source>Cones inside, boxes outside (Fig. 7)</source>
        <translation>Kegel innen, Kisten außen (Abb. 7)</translation>
    </message>
    <message>
        <source>Made of</source>
        <translation>Bestehend aus</translation>
    </message>
    <message>
        <source>Leg length</source>
        <translation>Schenkellänge</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Rows</source>
        <translation>Zeilen</translation>
    </message>
    <message>
        <source>Columns</source>
        <translation>Spalten</translation>
    </message>
    <message>
        <source>Cell size</source>
        <translation>Zellgröße</translation>
    </message>
</context>
<context>
    <name>qnav::ValidationPanel</name>
    <message>
        <source>Error:</source>
        <translation>Fehler:</translation>
    </message>
    <message>
        <source>Warning:</source>
        <translation>Warnung:</translation>
    </message>
    <message>
        <source>Click to select the items</source>
        <translation>Klicken, um die Elemente auszuwählen</translation>
    </message>
    <message>
        <source>Click to select the item</source>
        <translation>Klicken, um das Element auszuwählen</translation>
    </message>
    <message>
        <source>No problems: the maze is ready to run.</source>
        <translation>Keine Probleme: Das Labyrinth ist startbereit.</translation>
    </message>
</context>
</TS>
