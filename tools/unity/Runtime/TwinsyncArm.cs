// Drives a Panda imported with Unity's URDF Importer from the twin's pose stream: the receiver
// runs on its own thread; here, on the main thread, each frame takes the pose to draw (the
// twin's shown angles interpolated at now minus the play-out delay) and sets each joint's
// ArticulationBody xDrive.target, in degrees. An optional second Panda is the ghost: the true
// arm as of the newest reading received. The stream's state is drawn in a corner.
using UnityEngine;

namespace Twinsync
{
    [AddComponentMenu("twinsync/Twinsync Arm")]
    public sealed class TwinsyncArm : MonoBehaviour
    {
        [Tooltip("Where the twin endpoint streams poses ([twin] viewers of the session file).")]
        public string listenAddress = "127.0.0.1";
        public int listenPort = 47200;

        [Tooltip("The Panda's root (the imported URDF); its panda_link1..7 ArticulationBodies are found by name.")]
        public Transform arm;
        [Tooltip("A second imported Panda drawn as the true arm (optional).")]
        public Transform ghost;

        [Tooltip("Draw this far behind the newest pose, ms, so there are two poses to interpolate between (2 pose periods at 100 Hz).")]
        public float playoutDelayMs = 20f;
        [Tooltip("The stream counts as stale when its newest pose is older than this, ms.")]
        public float staleAfterMs = 250f;
        [Tooltip("0: the session heard from last; otherwise this session id (hex in the twin's log).")]
        public string session = "";
        public bool showStatus = true;
        [Tooltip("At start: stiff drives (they reach each target within a frame), no gravity, the base fixed.")]
        public bool configureDrives = true;
        public float stiffness = 100000f, damping = 10000f;

        PoseReceiver receiver;
        ArticulationBody[] armJoints, ghostJoints;
        readonly double[] shown = new double[Pose.Joints], truth = new double[Pose.Joints];
        string status = "starting";

        static ArticulationBody[] FindJoints(Transform root)
        {
            if (root == null) return null;
            var found = new ArticulationBody[Pose.Joints];
            foreach (var body in root.GetComponentsInChildren<ArticulationBody>())
            {
                for (int j = 0; j < Pose.Joints; j++)
                {
                    if (body.name == "panda_link" + (j + 1)) found[j] = body;
                }
            }
            for (int j = 0; j < Pose.Joints; j++)
            {
                if (found[j] == null)
                {
                    Debug.LogError("twinsync: no ArticulationBody named panda_link" + (j + 1) + " under " + root.name);
                    return null;
                }
            }
            return found;
        }

        void Configure(Transform root, ArticulationBody[] joints)
        {
            if (!configureDrives || joints == null) return;
            foreach (var body in root.GetComponentsInChildren<ArticulationBody>())
            {
                body.useGravity = false;
                if (body.isRoot) body.immovable = true;
            }
            foreach (var j in joints)
            {
                var drive = j.xDrive;
                drive.stiffness = stiffness;
                drive.damping = damping;
                drive.forceLimit = float.MaxValue;
                j.xDrive = drive;
            }
        }

        void OnEnable()
        {
            armJoints = FindJoints(arm);
            ghostJoints = FindJoints(ghost);
            Configure(arm, armJoints);
            Configure(ghost, ghostJoints);
            try
            {
                receiver = new PoseReceiver(listenPort, listenAddress);
                receiver.Start();
                status = "listening on " + listenAddress + ":" + listenPort;
            }
            catch (System.Exception e)
            {
                status = "cannot listen on " + listenAddress + ":" + listenPort + ": " + e.Message;
                Debug.LogError("twinsync: " + status);
            }
        }

        void OnDisable()
        {
            if (receiver != null) receiver.Dispose();
            receiver = null;
        }

        static void Apply(ArticulationBody[] joints, double[] q)
        {
            for (int j = 0; j < Pose.Joints; j++)
            {
                var drive = joints[j].xDrive;
                drive.target = (float)(q[j] * Mathf.Rad2Deg);
                joints[j].xDrive = drive;
            }
        }

        void Update()
        {
            if (receiver == null) return;
            ulong last;
            receiver.Sessions(out last);
            ulong id = last;
            if (!string.IsNullOrEmpty(session))
            {
                ulong.TryParse(session, System.Globalization.NumberStyles.HexNumber, null, out id);
            }
            double age;
            var state = receiver.State(id, staleAfterMs, out age);
            bool hasGhost;
            if (state != StreamState.NoStream && receiver.Sample(id, playoutDelayMs, shown, truth, out hasGhost))
            {
                if (armJoints != null) Apply(armJoints, shown);
                if (ghostJoints != null)
                {
                    ghost.gameObject.SetActive(hasGhost);
                    if (hasGhost) Apply(ghostJoints, truth);
                }
            }
            status = state == StreamState.NoStream
                ? "no pose yet on " + listenAddress + ":" + listenPort
                : string.Format("session {0:x16}: {1} (last pose {2:F0} ms ago), {3} poses, {4} malformed",
                    id, state == StreamState.Live ? "live" : "STALE", age, receiver.Received, receiver.Malformed);
        }

        void OnGUI()
        {
            if (showStatus) GUI.Label(new Rect(10, 10, 700, 24), "twinsync: " + status);
        }
    }
}
