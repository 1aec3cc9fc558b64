#ifndef SCANFORGE_SERVICES_INGEST_ADAPTER_INGEST_COMMAND_H_
#define SCANFORGE_SERVICES_INGEST_ADAPTER_INGEST_COMMAND_H_

namespace scanforge {

// `scanforge ingest FILE... [--data_dir=DIR]`: the ingest service run offline; prints the survey
// id. Arguments after the command name, argv[0] = "scanforge ingest"; returns the exit code.
int RunIngestCommand(int argc, char** argv);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_ADAPTER_INGEST_COMMAND_H_
