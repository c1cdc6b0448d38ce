#!/usr/bin/env python3
"""Generate ARDL's bundled robot models (URDF + MuJoCo MJCF) from one table per robot.

    make_robot_models.py lwr4  OUTDIR   -> OUTDIR/kuka_lwr4.urdf,    OUTDIR/kuka_lwr4.xml
    make_robot_models.py panda OUTDIR   -> OUTDIR/franka_panda.urdf, OUTDIR/franka_panda.xml
    make_robot_models.py lwr4-chain OUTDIR --arms N [--twist DEG] [--bend DEG]
                                        [--unlimited] [--no-friction]
                                        -> OUTDIR/kuka_lwr4_chainN.urdf, OUTDIR/kuka_lwr4_chainN.xml
                                           (+ OUTDIR/kuka_lwr4_chainN_armKK.xml for N > 12)

Every physical number (mass, centre of mass, inertia, joint origin, axis, limit, damping,
friction) is held as a decimal string in the tables below and written verbatim into both
files, so the URDF and the MJCF of a robot carry identical values.  Only derived quantities
(body quaternions from roll-pitch-yaw, visual-shape placement) are computed.

Conventions of the tables:
  * SI units, angles in radians.
  * inertial: mass, COM in the link frame, inertia tensor about the COM in link-frame
    axes.  ixy, ixz, iyz are tensor ENTRIES (-integral of x*y dm etc.), as URDF
    <inertia> and MJCF fullinertia expect.
  * joint origin xyz / rpy: pose of the child link frame in the parent link frame, URDF
    convention R = Rz(yaw) * Ry(pitch) * Rx(roll).

Pure Python 3, standard library only.  Sources of the numbers: see models/README.md and the
header comment written into every generated file.
"""

import argparse
import math
import os
import sys

SCRIPT = "models/tools/make_robot_models.py"

# Debian 12's tinyxml2 (9.0) refuses documents nested deeper than 100 elements.  One LWR arm
# adds 8 nested <body> levels, so a single MJCF document can hold at most 12 arms.
MAX_ARMS_PER_MJCF_FILE = 12


# --------------------------------------------------------------------------------------
# Parameter tables
# --------------------------------------------------------------------------------------
# Link row:  name, mass, com (x, y, z), inertia (ixx, ixy, ixz, iyy, iyz, izz), visual radius,
#            colour.  Visual radius/colour only drive the visual-only shapes.
# Joint row: name, parent, child, xyz, rpy, axis, lower, upper, effort, velocity,
#            damping, friction  (all revolute).

LWR4 = {
    "name": "kuka_lwr4",
    "title": "KUKA LWR IV (LWR 4+), 7 DOF, fixed base",
    "prefix": "lwr_",
    "colours": {"base": "0.55 0.55 0.55 1", "link": "1 0.45 0 1", "wrist": "0.3 0.3 0.3 1"},
    # Inertials: kuka-isir/rtt_lwr lwr_description/urdf/lwr.urdf.xacro @659fabe (SolidWorks
    # export).  Corrections applied when typing them in: every product of inertia negated
    # (SolidWorks prints +int(xy dm); the tensor entry is -int(xy dm)), and the link_7 COM
    # x, y round-off (~1e-16) set to 0.
    "links": [
        ("lwr_link_0", "1.21032454350876",
         ("-0.000638499331014356", "5.02538509694617e-06", "0.0482289968116927"),
         ("0.00262560565710656", "5.2754950052563e-07", "-3.77940202490646e-05",
          "0.00280724642508563", "2.56972470148208e-07", "0.00306998250407766"),
         0.07, "base"),
        ("lwr_link_1", "2.30339938771869",
         ("-6.33965437334127e-08", "0.0233273473346096", "0.118146290406178"),
         ("0.0156081163626041", "-5.97319920503909e-08", "1.64780770629425e-07",
          "0.0153467542173805", "-0.00319168949093809", "0.00440736079943446"),
         0.06, "link"),
        ("lwr_link_2", "2.30343543179071",
         ("1.26774962153076e-06", "-0.032746486541291", "0.0736556727355962"),
         ("0.0142348526057094", "3.73763310100809e-08", "-1.70703603169075e-07",
          "0.0141319978448755", "-0.00228090337255746", "0.00424792208583136"),
         0.06, "link"),
        ("lwr_link_3", "2.30342143971329",
         ("-1.40921289121243e-06", "-0.0233297626126898", "0.11815047247629"),
         ("0.0156098024078732", "-4.75479645197283e-08", "-1.17852233217589e-07",
          "0.0153476851366831", "0.00319215869825882", "0.0044071430916942"),
         0.06, "link"),
        ("lwr_link_4", "2.30343586527606",
         ("1.12239473548659e-07", "0.0327442387470235", "0.073658815701594"),
         ("0.0142336552604204", "5.89296043886227e-08", "1.568273589226e-07",
          "0.0141315528954361", "0.00228056254422505", "0.00424816761410708"),
         0.06, "link"),
        ("lwr_link_5", "1.60059828363332",
         ("-6.00824789920296e-07", "0.0207751869661564", "0.0862053948486382"),
         ("0.00880806620496216", "-1.22820321842462e-07", "5.66844221164893e-08",
          "0.00813520145401624", "-0.00261443543508601", "0.00359712267754715"),
         0.055, "link"),
        ("lwr_link_6", "1.49302436988808",
         ("-2.64519244286276e-08", "-0.00451753627467652", "-0.00295324741635017"),
         ("0.00298541138330797", "3.97658663154265e-09", "1.71667243685877e-09",
          "0.00299834927882566", "2.53647350791604e-05", "0.00323627047307316"),
         0.05, "wrist"),
        ("lwr_link_7", "0.108688241139613",
         ("0", "0", "-0.015814675599801"),
         ("4.17908737998876e-05", "0", "0",
          "4.17908737998876e-05", "0", "7.00756879151782e-05"),
         0.04, "wrist"),
    ],
    # Joint origins / axes: rtt_lwr (KUKA d = 0.3105 / 0.4 / 0.39 / 0.078 m).  Limits:
    # CentroEPiaggio/kuka-lwr: +-170 / +-120 deg; 110, 110, 128, 128, 204, 184, 184 deg/s
    # (converted as deg * pi / 180); 176, 176, 100, 100, 100, 38, 38 N m.
    # Damping [N m s/rad] and Coulomb friction [N m]: our own small values.
    "joints": [
        ("lwr_joint_1", "lwr_link_0", "lwr_link_1", "0 0 0.102", "0 0 0", "0 0 1",
         "-2.9670597283903604", "2.9670597283903604", "176.0", "1.9198621771937625", "0.2", "0.3"),
        ("lwr_joint_2", "lwr_link_1", "lwr_link_2", "0 0 0.2085", "0 0 0", "0 -1 0",
         "-2.0943951023931953", "2.0943951023931953", "176.0", "1.9198621771937625", "0.2", "0.3"),
        ("lwr_joint_3", "lwr_link_2", "lwr_link_3", "0 0 0.1915", "0 0 0", "0 0 1",
         "-2.9670597283903604", "2.9670597283903604", "100.0", "2.234021442552742", "0.1", "0.2"),
        ("lwr_joint_4", "lwr_link_3", "lwr_link_4", "0 0 0.2085", "0 0 0", "0 1 0",
         "-2.0943951023931953", "2.0943951023931953", "100.0", "2.234021442552742", "0.1", "0.2"),
        ("lwr_joint_5", "lwr_link_4", "lwr_link_5", "0 0 0.1915", "0 0 0", "0 0 1",
         "-2.9670597283903604", "2.9670597283903604", "100.0", "3.560471674068432", "0.05", "0.1"),
        ("lwr_joint_6", "lwr_link_5", "lwr_link_6", "0 0 0.1985", "0 0 0", "0 -1 0",
         "-2.0943951023931953", "2.0943951023931953", "38.0", "3.211405823669566", "0.05", "0.05"),
        ("lwr_joint_7", "lwr_link_6", "lwr_link_7", "0 0 0.078", "0 0 0", "0 0 1",
         "-2.9670597283903604", "2.9670597283903604", "38.0", "3.211405823669566", "0.05", "0.05"),
    ],
    # The lwr_link_7 frame IS the mechanical flange frame (origin on the flange face).
    "flange": {"site": "lwr_flange", "xyz": "0 0 0", "fixed_link": None},
}

PANDA = {
    "name": "franka_panda",
    "title": "Franka Emika Panda arm without hand, 7 DOF, fixed base",
    "prefix": "panda_",
    "colours": {"base": "0.92 0.92 0.92 1", "link": "0.92 0.92 0.92 1", "wrist": "0.3 0.3 0.3 1"},
    # Inertials: franka_ros franka_description/robots/common/inertial.yaml (Gaz et al. 2019),
    # already tensor entries; no sign change.
    "links": [
        ("panda_link0", "0.629769",
         ("-0.041018", "-0.00014", "0.049974"),
         ("0.00315", "8.2904e-07", "0.00015", "0.00388", "8.2299e-06", "0.004285"),
         0.08, "base"),
        ("panda_link1", "4.970684",
         ("0.003875", "0.002081", "-0.04762"),
         ("0.70337", "-0.000139", "0.006772", "0.70661", "0.019169", "0.009117"),
         0.065, "link"),
        ("panda_link2", "0.646926",
         ("-0.003141", "-0.02872", "0.003495"),
         ("0.007962", "-0.003925", "0.010254", "0.02811", "0.000704", "0.025995"),
         0.06, "link"),
        ("panda_link3", "3.228604",
         ("0.027518", "0.039252", "-0.066502"),
         ("0.037242", "-0.004761", "-0.011396", "0.036155", "-0.012805", "0.01083"),
         0.06, "link"),
        ("panda_link4", "3.587895",
         ("-0.05317", "0.104419", "0.027454"),
         ("0.025853", "0.007796", "-0.001332", "0.019552", "0.008641", "0.028323"),
         0.06, "link"),
        ("panda_link5", "1.225946",
         ("-0.011953", "0.041065", "-0.038437"),
         ("0.035549", "-0.002117", "-0.004037", "0.029474", "0.000229", "0.008627"),
         0.06, "link"),
        ("panda_link6", "1.666555",
         ("0.060149", "-0.014117", "-0.010517"),
         ("0.001964", "0.000109", "-0.001158", "0.004354", "0.000341", "0.005433"),
         0.05, "wrist"),
        ("panda_link7", "0.735522",
         ("0.010517", "-0.004252", "0.061597"),
         ("0.012516", "-0.000428", "-0.001196", "0.010027", "-0.000741", "0.004815"),
         0.045, "wrist"),
    ],
    # Kinematics: franka_ros robots/common/franka_arm.xacro.  Limits:
    # robots/panda/joint_limits.yaml.  Damping / friction: our own small values.
    "joints": [
        ("panda_joint1", "panda_link0", "panda_link1", "0 0 0.333", "0 0 0", "0 0 1",
         "-2.8973", "2.8973", "87.0", "2.175", "0.1", "0.2"),
        ("panda_joint2", "panda_link1", "panda_link2", "0 0 0", "-1.5707963267948966 0 0", "0 0 1",
         "-1.7628", "1.7628", "87.0", "2.175", "0.1", "0.2"),
        ("panda_joint3", "panda_link2", "panda_link3", "0 -0.316 0", "1.5707963267948966 0 0", "0 0 1",
         "-2.8973", "2.8973", "87.0", "2.175", "0.1", "0.2"),
        ("panda_joint4", "panda_link3", "panda_link4", "0.0825 0 0", "1.5707963267948966 0 0", "0 0 1",
         "-3.0718", "-0.0698", "87.0", "2.175", "0.1", "0.2"),
        ("panda_joint5", "panda_link4", "panda_link5", "-0.0825 0.384 0", "-1.5707963267948966 0 0", "0 0 1",
         "-2.8973", "2.8973", "12.0", "2.61", "0.05", "0.05"),
        ("panda_joint6", "panda_link5", "panda_link6", "0 0 0", "1.5707963267948966 0 0", "0 0 1",
         "-0.0175", "3.7525", "12.0", "2.61", "0.05", "0.05"),
        ("panda_joint7", "panda_link6", "panda_link7", "0.088 0 0", "1.5707963267948966 0 0", "0 0 1",
         "-2.8973", "2.8973", "12.0", "2.61", "0.05", "0.05"),
    ],
    # Flange: massless panda_link8, 0.107 m along link7 z (fixed joint panda_joint8).  The MJCF
    # has a site of that name instead of a body.
    "flange": {"site": "panda_link8", "xyz": "0 0 0.107",
               "fixed_link": ("panda_link8", "panda_joint8")},
}

ROBOTS = {"lwr4": LWR4, "panda": PANDA}


# --------------------------------------------------------------------------------------
# Header comments (provenance and licence of the numbers)
# --------------------------------------------------------------------------------------

LWR4_SOURCES = """\
Sources of the numbers (re-typed physical data; no file or text copied):
  * Joint origins, axis signs and inertials (mass, COM, inertia): kuka-isir/rtt_lwr,
    lwr_description/urdf/lwr.urdf.xacro at commit 659fabefd8f6db6e0cf751caf37df4d273a4fec8
    (2015-05-13, SolidWorks CAD export by A. Hoarau).  The joint origins are unchanged up to
    b832697be9fb196607c5ed7aadad6964a880db49.  The inflated inertias introduced by commit
    7b97bd5fb9abda1cde6a004e8259978027cb3625 (2016) are NOT used.
  * Joint position, velocity and torque limits: CentroEPiaggio/kuka-lwr,
    lwr_description/model/kuka_lwr.urdf.xacro at commit f9b638a3afe41e8bd6efc0a2e8b47b3d5e4c5f6c.
  * Corrections: products of inertia ixy, ixz, iyz sign-flipped (the CAD export gives
    +int(xy dm); URDF/MJCF want the tensor entry -int(xy dm); confirmed against the link
    meshes); link_7 COM x, y round-off (about 1e-16) set to 0.
  * Joint damping and Coulomb friction are our own small values (unmodelled friction).
  * Cross-checked against KUKA DH data (d = 0.3105, 0.4, 0.39, 0.078 m) as used by Gaz,
    Flacco, De Luca (ICRA 2014) and P. Corke's Robotics Toolbox.
Licence of the numeric data: the inertials and joint origins come from kuka-isir/rtt_lwr,
  which is licensed CeCILL-C; the limits come from CentroEPiaggio/kuka-lwr (Unlicense in the
  repository LICENSE, GPLv2 in lwr_description/package.xml).  Only numbers were taken.
  Review the CeCILL-C origin if permissive provenance is required for numeric data."""

PANDA_SOURCES = """\
Sources of the numbers (re-typed physical data; no file or text copied):
  * frankaemika/franka_ros, package franka_description, commit
    c11f000c2737acc22ed8dfeff40555b2644a4294 (tag 0.10.2; package.xml says 0.10.1):
    robots/common/franka_arm.xacro (joint origins, axes, flange panda_link8 at 0.107 m),
    robots/panda/joint_limits.yaml (position, velocity, torque limits),
    robots/common/inertial.yaml (mass, COM, inertia of link0..link7).
  * The inertials are not official Franka values but the identified, physically feasible
    parameters of C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic
    Identification of the Franka Emika Panda Robot With Retrieval of Feasible Parameters
    Using Penalty-Based Optimization", IEEE RA-L 4(4), 2019.  Products of inertia are
    already tensor entries; no sign correction was needed.
  * Modifications: meshes replaced by simple visual shapes, hand and self-collision links
    omitted, upstream joint dynamics replaced by our own small damping and friction.
Licence of the numeric data: derived from franka_ros, Copyright Franka Robotics GmbH,
  Apache License 2.0; see models/franka_panda.NOTICE."""

SOURCES = {"kuka_lwr4": LWR4_SOURCES, "franka_panda": PANDA_SOURCES}


def xml_comment(text, indent=""):
    """Return an XML comment; refuses text that would be invalid inside a comment."""
    if "--" in text or text.endswith("-"):
        raise ValueError("'--' is not allowed inside an XML comment: %r" % text)
    lines = text.split("\n")
    body = ("\n" + indent + "     ").join(lines)
    return indent + "<!-- " + body + " -->\n"


# --------------------------------------------------------------------------------------
# Small numeric helpers (only for derived values)
# --------------------------------------------------------------------------------------

def fnum(x, digits=None):
    """Shortest round-trip decimal for a float ('0' for zero, no trailing '.0')."""
    x = float(x)
    if x == 0.0:
        return "0"
    s = repr(x) if digits is None else "%.*g" % (digits, x)
    if s.endswith(".0"):
        s = s[:-2]
    return s


def vec(v, digits=12):
    return " ".join(fnum(c, digits) for c in v)


def floats(s):
    return [float(c) for c in s.split()]


def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def quat_from_rpy(roll, pitch, yaw):
    """Unit quaternion (w, x, y, z) of R = Rz(yaw) Ry(pitch) Rx(roll)."""
    qx = (math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0)
    qy = (math.cos(pitch / 2), 0.0, math.sin(pitch / 2), 0.0)
    qz = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    return quat_mul(qz, quat_mul(qy, qx))


def quat_attr(rpy_string):
    r, p, y = floats(rpy_string)
    if r == 0.0 and p == 0.0 and y == 0.0:
        return ""
    return ' quat="%s"' % " ".join(fnum(c) for c in quat_from_rpy(r, p, y))


def rpy_z_to(d):
    """URDF rpy (roll, pitch, 0) that turns the +z axis onto direction d."""
    dx, dy, dz = d
    n = math.sqrt(dx * dx + dy * dy + dz * dz)
    dx, dy, dz = dx / n, dy / n, dz / n
    return (math.atan2(-dy, math.hypot(dx, dz)), math.atan2(dx, dz), 0.0)


# --------------------------------------------------------------------------------------
# Model assembly
# --------------------------------------------------------------------------------------

class Link(object):
    def __init__(self, row, prefix=""):
        name, mass, com, inertia, radius, colour = row
        self.name = prefix + name
        self.mass = mass
        self.com = " ".join(com)
        # URDF order: ixx ixy ixz iyy iyz izz
        self.ixx, self.ixy, self.ixz, self.iyy, self.iyz, self.izz = inertia
        self.radius = radius
        self.colour = colour
        self.shapes = []   # visual-only: ("sphere", centre, r) / ("cylinder", p0, p1, r)

    def fullinertia(self):
        # MJCF order: ixx iyy izz ixy ixz iyz (same strings as the URDF)
        return " ".join((self.ixx, self.iyy, self.izz, self.ixy, self.ixz, self.iyz))


class Joint(object):
    def __init__(self, row, prefix="", friction=True):
        (name, parent, child, xyz, rpy, axis, lower, upper, effort, velocity,
         damping, coulomb) = row
        self.name = prefix + name
        self.parent = prefix + parent
        self.child = prefix + child
        self.xyz, self.rpy, self.axis = xyz, rpy, axis
        self.lower, self.upper, self.effort, self.velocity = lower, upper, effort, velocity
        self.damping = damping if friction else "0"
        self.friction = coulomb if friction else "0"


def add_visuals(robot, links, joints):
    """Visual-only skeleton: a cylinder from each link origin to the next joint (or to the
    flange), a sphere on each joint axis, a disc on the flange.  Not physical data."""
    child_joint = {j.parent: j for j in joints}
    flange = floats(robot["flange"]["xyz"])
    for i, link in enumerate(links):
        r = link.radius
        if i > 0:
            link.shapes.append(("sphere", (0.0, 0.0, 0.0), 1.1 * r))
        if link.name in child_joint:
            end = floats(child_joint[link.name].xyz)
        else:
            end = flange
        if math.sqrt(sum(c * c for c in end)) > 1e-9:
            link.shapes.append(("cylinder", (0.0, 0.0, 0.0), tuple(end), r))
        if link.name not in child_joint:   # flange disc, 2 cm thick, behind the face
            link.shapes.append(("cylinder", (end[0], end[1], end[2] - 0.02), tuple(end), r))


def build_arm(robot, prefix="", friction=True):
    links = [Link(row, prefix) for row in robot["links"]]
    joints = [Joint(row, prefix, friction) for row in robot["joints"]]
    add_visuals(robot, links, joints)
    return links, joints


# --------------------------------------------------------------------------------------
# URDF writer
# --------------------------------------------------------------------------------------

def urdf_link(link):
    out = ['  <link name="%s">\n' % link.name,
           '    <inertial>\n',
           '      <origin xyz="%s" rpy="0 0 0"/>\n' % link.com,
           '      <mass value="%s"/>\n' % link.mass,
           '      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>\n'
           % (link.ixx, link.ixy, link.ixz, link.iyy, link.iyz, link.izz),
           '    </inertial>\n']
    for shape in link.shapes:
        if shape[0] == "sphere":
            origin = '<origin xyz="%s" rpy="0 0 0"/>' % vec(shape[1])
            geom = '<sphere radius="%s"/>' % fnum(shape[2], 12)
        else:
            p0, p1, r = shape[1], shape[2], shape[3]
            d = [b - a for a, b in zip(p0, p1)]
            mid = [(a + b) / 2 for a, b in zip(p0, p1)]
            length = math.sqrt(sum(c * c for c in d))
            origin = '<origin xyz="%s" rpy="%s"/>' % (vec(mid), vec(rpy_z_to(d)))
            geom = '<cylinder radius="%s" length="%s"/>' % (fnum(r, 12), fnum(length, 12))
        out.append('    <visual>\n      %s\n      <geometry>%s</geometry>\n'
                   '      <material name="%s"/>\n    </visual>\n' % (origin, geom, link.colour))
    out.append('  </link>\n')
    return "".join(out)


def urdf_joint(j):
    return ('  <joint name="%s" type="revolute">\n'
            '    <parent link="%s"/>\n'
            '    <child link="%s"/>\n'
            '    <origin xyz="%s" rpy="%s"/>\n'
            '    <axis xyz="%s"/>\n'
            '    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>\n'
            '    <dynamics damping="%s" friction="%s"/>\n'
            '  </joint>\n'
            % (j.name, j.parent, j.child, j.xyz, j.rpy, j.axis,
               j.lower, j.upper, j.effort, j.velocity, j.damping, j.friction))


def urdf_fixed_joint(name, parent, child, xyz, rpy):
    return ('  <joint name="%s" type="fixed">\n'
            '    <parent link="%s"/>\n'
            '    <child link="%s"/>\n'
            '    <origin xyz="%s" rpy="%s"/>\n'
            '  </joint>\n' % (name, parent, child, xyz, rpy))


def urdf_document(model_name, header, colours, arms, junctions, flange_links):
    """arms: list of (links, joints); junctions: list of fixed joints between arms."""
    out = ['<?xml version="1.0"?>\n', xml_comment(header), '<robot name="%s">\n' % model_name]
    for key in ("base", "link", "wrist"):
        out.append('  <material name="%s"><color rgba="%s"/></material>\n' % (key, colours[key]))
    for links, joints in arms:
        for link in links:
            out.append(urdf_link(link))
        for j in joints:
            out.append(urdf_joint(j))
    for fixed in flange_links:
        link_name, joint_name, parent, xyz = fixed
        out.append('  <link name="%s"/>\n' % link_name)
        out.append(urdf_fixed_joint(joint_name, parent, link_name, xyz, "0 0 0"))
    for name, parent, child, rpy in junctions:
        out.append(urdf_fixed_joint(name, parent, child, "0 0 0", rpy))
    out.append('</robot>\n')
    return "".join(out)


# --------------------------------------------------------------------------------------
# MJCF writer
# --------------------------------------------------------------------------------------

def mjcf_geoms(link, colours, ind):
    out = []
    rgba = colours[link.colour]
    for shape in link.shapes:
        if shape[0] == "sphere":
            out.append('%s<geom type="sphere" pos="%s" size="%s" rgba="%s"/>\n'
                       % (ind, vec(shape[1]), fnum(shape[2], 12), rgba))
        else:
            out.append('%s<geom type="cylinder" fromto="%s %s" size="%s" rgba="%s"/>\n'
                       % (ind, vec(shape[1]), vec(shape[2]), fnum(shape[3], 12), rgba))
    return "".join(out)


def mjcf_arm_open(links, joints, colours, site, site_xyz, base_quat, depth):
    """Open the nested bodies of one arm.  Returns (text, depth of the last body's content).
    The caller appends what goes inside the last link and then closes len(links) bodies."""
    out = []
    joint_of = {j.child: j for j in joints}
    for i, link in enumerate(links):
        ind = "  " * (depth + i)
        if i == 0:
            pos, quat = "0 0 0", base_quat
        else:
            j = joint_of[link.name]
            pos, quat = j.xyz, quat_attr(j.rpy)
        out.append('%s<body name="%s" pos="%s"%s>\n' % (ind, link.name, pos, quat))
        ind2 = ind + "  "
        out.append('%s<inertial pos="%s" mass="%s" fullinertia="%s"/>\n'
                   % (ind2, link.com, link.mass, link.fullinertia()))
        if i > 0:
            j = joint_of[link.name]
            out.append('%s<joint name="%s" axis="%s" range="%s %s" damping="%s" frictionloss="%s"/>\n'
                       % (ind2, j.name, j.axis, j.lower, j.upper, j.damping, j.friction))
        out.append(mjcf_geoms(link, colours, ind2))
    ind2 = "  " * (depth + len(links))
    out.append('%s<site name="%s" pos="%s" size="0.01" rgba="1 0 0 1"/>\n' % (ind2, site, site_xyz))
    return "".join(out), depth + len(links)


def mjcf_arm_close(nlinks, depth):
    return "".join("%s</body>\n" % ("  " * (depth + i)) for i in reversed(range(nlinks)))


def mjcf_head(model_name, header, nv):
    return "".join([
        xml_comment(header),
        '<mujoco model="%s">\n' % model_name,
        '  <compiler angle="radian"/>\n',
        '  <option timestep="0.001" gravity="0 0 -9.81"/>\n',
        # constraint rows: one frictionloss row per DOF plus active joint limits
        '  <size njmax="%d" nconmax="50"/>\n' % max(500, 3 * nv),
        '  <default>\n',
        '    <joint type="hinge" limited="true" armature="0"/>\n',
        '    <geom contype="0" conaffinity="0" group="1"/>\n',
        '    <site group="2"/>\n',
        '  </default>\n',
        '  <worldbody>\n',
        '    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>\n',
        '    <geom name="ground" type="plane" size="3 3 0.05" rgba="0.75 0.78 0.8 1" group="0"/>\n',
    ])


def mjcf_actuators(joints, limited):
    out = ['  <actuator>\n']
    for j in joints:
        if limited:
            out.append('    <motor name="%s_motor" joint="%s" gear="1" ctrllimited="true" ctrlrange="-%s %s"/>\n'
                       % (j.name, j.name, j.effort, j.effort))
        else:
            out.append('    <motor name="%s_motor" joint="%s" gear="1" ctrllimited="false"/>\n'
                       % (j.name, j.name))
    out.append('  </actuator>\n')
    return "".join(out)


# --------------------------------------------------------------------------------------
# Targets
# --------------------------------------------------------------------------------------

def write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)
    return path


def generated_note(target_args):
    return ("Generated by %s (%s).\n"
            "Do not edit: change the table in the script and regenerate.  See models/README.md."
            % (SCRIPT, target_args))


def make_single(key, outdir):
    robot = ROBOTS[key]
    name = robot["name"]
    links, joints = build_arm(robot)
    flange = robot["flange"]
    header = "\n".join([
        robot["title"] + ". ARDL bundled model, @FORMAT@.",
        generated_note("target %s" % key),
        "Inertial: mass, COM in the link frame, inertia about the COM in link-frame axes;",
        "ixy, ixz, iyz are tensor entries.  The URDF and the MJCF carry identical decimal strings.",
        SOURCES[name]])
    fixed = []
    if flange["fixed_link"]:
        fixed.append((flange["fixed_link"][0], flange["fixed_link"][1], links[-1].name, flange["xyz"]))
    urdf = urdf_document(name, header.replace("@FORMAT@", "URDF"), robot["colours"], [(links, joints)], [], fixed)

    body, depth = mjcf_arm_open(links, joints, robot["colours"], flange["site"], flange["xyz"], "", 2)
    mjcf = "".join([mjcf_head(name, header.replace("@FORMAT@", "MuJoCo MJCF"), len(joints)), body,
                    mjcf_arm_close(len(links), 2), '  </worldbody>\n',
                    mjcf_actuators(joints, True), '</mujoco>\n'])
    return [write(os.path.join(outdir, name + ".urdf"), urdf),
            write(os.path.join(outdir, name + ".xml"), mjcf)]


def angle_string(deg):
    return "0" if deg == 0 else fnum(math.radians(deg))


def make_chain(outdir, narms, twist_deg, bend_deg, unlimited, friction):
    robot = LWR4
    name = "kuka_lwr4_chain%d" % narms
    arms = [build_arm(robot, "a%02d_" % k, friction) for k in range(narms)]
    rpy = "%s 0 %s" % (angle_string(bend_deg), angle_string(twist_deg))
    junctions = [("a%02d_to_a%02d" % (k, k + 1), arms[k][0][-1].name, arms[k + 1][0][0].name, rpy)
                 for k in range(narms - 1)]
    all_joints = [j for _, joints in arms for j in joints]
    nv = len(all_joints)
    args = "target lwr4-chain, arms=%d, twist=%s deg, bend=%s deg, unlimited=%s, no-friction=%s" % (
        narms, fnum(twist_deg), fnum(bend_deg), "yes" if unlimited else "no",
        "no" if friction else "yes")
    header = "\n".join([
        "Chain of %d KUKA LWR IV arms, %d DOF, fixed base. ARDL benchmark model, @FORMAT@." % (narms, nv),
        generated_note(args),
        "Arm k is the single LWR IV model (kuka_lwr4.urdf) with every name prefixed aKK_.",
        "a00_lwr_link_0 is welded to the world at the origin; fixed joint aKK_to_aMM (MM = KK+1)",
        "goes from aKK_lwr_link_7 (flange) to aMM_lwr_link_0 with xyz = 0 0 0 and",
        "rpy = bend 0 twist = %s, i.e. R = Rz(twist) Rx(bend)." % rpy,
        "Joint damping and friction: %s.  MJCF motors: %s." % (
            "as in kuka_lwr4" if friction else "all zero",
            "unclamped (ctrllimited false); the URDF keeps the effort limits" if unlimited
            else "clamped to the effort limits"),
        "Inertial: mass, COM in the link frame, inertia about the COM in link-frame axes;",
        "ixy, ixz, iyz are tensor entries.  The URDF and the MJCF carry identical decimal strings.",
        LWR4_SOURCES])

    urdf = urdf_document(name, header.replace("@FORMAT@", "URDF"), robot["colours"], arms, junctions, [])
    files = [write(os.path.join(outdir, name + ".urdf"), urdf)]

    site = robot["flange"]["site"]
    site_xyz = robot["flange"]["xyz"]
    junction_quat = quat_attr(rpy)
    nlinks = len(arms[0][0])
    head = mjcf_head(name, header.replace("@FORMAT@", "MuJoCo MJCF"), nv)
    tail = "".join(['  </worldbody>\n', mjcf_actuators(all_joints, not unlimited), '</mujoco>\n'])

    def arm_text(k, depth, inner):
        links, joints = arms[k]
        body, d = mjcf_arm_open(links, joints, robot["colours"], "a%02d_%s" % (k, site), site_xyz,
                                junction_quat if k > 0 else "", depth)
        return body + inner(d) + mjcf_arm_close(nlinks, depth)

    if narms <= MAX_ARMS_PER_MJCF_FILE:
        def nested(k, depth):
            if k == narms:
                return ""
            return arm_text(k, depth, lambda d: nested(k + 1, d))
        files.append(write(os.path.join(outdir, name + ".xml"), head + nested(0, 2) + tail))
    else:
        # Main file + one include file per arm; arm k's file includes arm k+1's file inside
        # aKK_lwr_link_7.  Each file is parsed on its own, so the depth limit is per arm.
        def inc_name(k):
            return "%s_arm%02d.xml" % (name, k)
        for k in range(narms):
            def inner(d, k=k):
                if k + 1 == narms:
                    return ""
                return '%s<include file="%s"/>\n' % ("  " * d, inc_name(k + 1))
            note = ("Arm %d of %d of %s (MuJoCo include file, loaded via %s).\n"
                    "Generated by %s; sources, licence and conventions: see the header of %s."
                    % (k, narms, name, name + ".xml" if k == 0 else inc_name(k - 1), SCRIPT,
                       name + ".xml"))
            text = xml_comment(note) + "<mujocoinclude>\n" + arm_text(k, 1, inner) + "</mujocoinclude>\n"
            files.append(write(os.path.join(outdir, inc_name(k)), text))
        main = head + '    <include file="%s"/>\n' % inc_name(0) + tail
        files.append(write(os.path.join(outdir, name + ".xml"), main))
    return files


def main(argv=None):
    p = argparse.ArgumentParser(
        description="Generate ARDL's bundled robot models (URDF + MJCF) from the tables in this script.")
    p.add_argument("target", choices=["lwr4", "panda", "lwr4-chain"])
    p.add_argument("outdir")
    p.add_argument("--arms", type=int, help="lwr4-chain: number of arms N (7N DOF)")
    p.add_argument("--twist", type=float, default=0.0,
                   help="lwr4-chain: junction rotation about the flange z axis [deg] (default 0)")
    p.add_argument("--bend", type=float, default=0.0,
                   help="lwr4-chain: junction rotation about the flange x axis [deg] (default 0)")
    p.add_argument("--unlimited", action="store_true",
                   help="lwr4-chain: MJCF motors without ctrlrange clamp (ctrllimited=false)")
    p.add_argument("--no-friction", action="store_true",
                   help="lwr4-chain: zero joint damping and Coulomb friction in both files")
    a = p.parse_args(argv)

    if a.target != "lwr4-chain":
        if a.arms is not None or a.twist or a.bend or a.unlimited or a.no_friction:
            p.error("--arms/--twist/--bend/--unlimited/--no-friction apply to lwr4-chain only")
    elif a.arms is None or a.arms < 1:
        p.error("lwr4-chain needs --arms N with N >= 1")
    for v in (a.twist, a.bend):
        if not math.isfinite(v):
            p.error("angles must be finite")

    os.makedirs(a.outdir, exist_ok=True)
    if a.target == "lwr4-chain":
        files = make_chain(a.outdir, a.arms, a.twist, a.bend, a.unlimited, not a.no_friction)
    else:
        files = make_single(a.target, a.outdir)
    for f in files:
        print(f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
