"""Making the plug-in nodes (kinds "scas", "dcs", "pilot"; see fspk_core.runtime.registry)."""
from fspk_core.contract.protocol import ParticipantSpec
from fspk_core.runtime.section import SectionNode


def law_kind(cls):
    """(make_node, participant_spec) of a control law built from its options alone."""
    def make_node(namespace, participant, options, context):
        return SectionNode(cls, namespace=namespace, model=cls(**options),
                           participant=participant, context=context)

    def participant_spec(participant, options):
        return ParticipantSpec(participant, tuple(cls.inputs), tuple(cls.outputs))
    return make_node, participant_spec
