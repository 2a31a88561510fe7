"""Simulation: a PyBullet Robotiq 3-Finger hand, objects, depth cameras, labelling, datagen.

=====================  ==================================================================
module                 what it holds
=====================  ==================================================================
``world``              solver/trial settings (``SimParams``), the headless client, plane
``hand``               the hand's URDF generated from the gripper spec; under-actuated close
``objects``            the pybullet_data catalogue, size classes, masses, the fixed split
``camera``             EGL depth rendering, depth → points, sensor noise, the 54° view pair
``grasp``              one grasp attempt (pre-grasp → palm pose → close → plane removed → hold)
``label``              one labelled sample: object at rest, two views, GEN, n attempts each
``shards``             moved to ``multigrasp.shards`` (the shard format, shared with train)
``datagen``            shard tasks on local processes or Ray; resume; retries
``pool``               the one local process-pool runner (crash recovery, retry budget)
``card``               the dataset card (``data/dataset.json``) and its Markdown README
``agreement``          fixed trial sets to compare trial settings (fast vs converged)
``scenes``             the bundled cluttered-table demo scene (``examples/scene.npz``)
``clearing``           the Table II clearing benchmark
=====================  ==================================================================
"""
