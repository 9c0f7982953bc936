package ua.lab4.gles.engine.scene

/** A map-backed store of [LabSnapshotCodec]'s entries, as a Bundle is: a value of another kind reads as absent. */
internal class MapStore :
    LabSnapshotCodec.Sink,
    LabSnapshotCodec.Source {
    val values = linkedMapOf<String, Any>()

    override fun putString(key: String, value: String) {
        values[key] = value
    }

    override fun putFloat(key: String, value: Float) {
        values[key] = value
    }

    override fun putFloats(key: String, value: FloatArray) {
        values[key] = value
    }

    override fun putBoolean(key: String, value: Boolean) {
        values[key] = value
    }

    override fun string(key: String): String? = values[key] as? String

    override fun float(key: String): Float? = values[key] as? Float

    override fun floats(key: String): FloatArray? = values[key] as? FloatArray

    override fun boolean(key: String): Boolean? = values[key] as? Boolean
}
