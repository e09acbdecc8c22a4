//! TLS (rustls through tonic) for servers and clients, from PEM files. A server with
//! `--tls-client-ca` asks every caller for a certificate signed by that CA (mutual TLS),
//! which authenticates callers as a bearer token does.
use anyhow::Context as _;
use std::path::{Path, PathBuf};
use tonic::transport::{Certificate, ClientTlsConfig, Endpoint, Identity, ServerTlsConfig};

/// A server's TLS files.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct TlsSettings {
    /// Serve TLS with this PEM certificate (chain); needs --tls-key.
    #[arg(long, env = "STAR_TLS_CERT", requires = "tls_key")]
    pub tls_cert: Option<PathBuf>,
    /// The PEM private key of --tls-cert.
    #[arg(long, env = "STAR_TLS_KEY", requires = "tls_cert")]
    pub tls_key: Option<PathBuf>,
    /// Require client certificates signed by this PEM CA (mutual TLS; needs --tls-cert).
    #[arg(long, env = "STAR_TLS_CLIENT_CA", requires = "tls_cert")]
    pub tls_client_ca: Option<PathBuf>,
}

fn read(path: &Path, what: &str) -> anyhow::Result<Vec<u8>> {
    std::fs::read(path).with_context(|| format!("cannot read the {what} {}", path.display()))
}

impl TlsSettings {
    /// The server's TLS configuration, or None for plaintext.
    pub fn server_config(&self) -> anyhow::Result<Option<ServerTlsConfig>> {
        let (Some(cert), Some(key)) = (&self.tls_cert, &self.tls_key) else {
            anyhow::ensure!(
                self.tls_cert.is_none() && self.tls_key.is_none() && self.tls_client_ca.is_none(),
                "--tls-cert, --tls-key and --tls-client-ca: give the certificate and its key"
            );
            return Ok(None);
        };
        let identity = Identity::from_pem(
            read(cert, "TLS certificate (--tls-cert)")?,
            read(key, "TLS key (--tls-key)")?,
        );
        let mut config = ServerTlsConfig::new().identity(identity);
        if let Some(ca) = &self.tls_client_ca {
            config = config.client_ca_root(Certificate::from_pem(read(
                ca,
                "client CA (--tls-client-ca)",
            )?));
        }
        Ok(Some(config))
    }

    /// Whether callers must present a certificate (which authenticates them).
    pub fn mutual(&self) -> bool {
        self.tls_client_ca.is_some()
    }
}

/// The CA a client trusts for `https://` services (default: the system's roots are not
/// used; a private CA is the norm for a fleet's services).
pub const CLIENT_CA_ENV: &str = "STAR_TLS_CA";
/// A client certificate and key for servers that require mutual TLS.
pub const CLIENT_CERT_ENV: &str = "STAR_TLS_CLIENT_CERT";
pub const CLIENT_KEY_ENV: &str = "STAR_TLS_CLIENT_KEY";

/// An endpoint for `url`: plaintext for `http://`; for `https://`, TLS trusting the CA in
/// STAR_TLS_CA, presenting STAR_TLS_CLIENT_CERT/KEY when set (mutual TLS).
pub fn client_endpoint(url: &str) -> anyhow::Result<Endpoint> {
    let endpoint = Endpoint::from_shared(url.to_owned())
        .with_context(|| format!("bad service address '{}'", star_domain::redact_url(url)))?;
    if !url.starts_with("https://") {
        return Ok(endpoint);
    }
    let var = |name: &str| std::env::var_os(name).map(PathBuf::from);
    let ca = var(CLIENT_CA_ENV).with_context(|| {
        format!("{url}: an https:// service needs the CA that signed it in {CLIENT_CA_ENV}")
    })?;
    let mut config =
        ClientTlsConfig::new().ca_certificate(Certificate::from_pem(read(&ca, CLIENT_CA_ENV)?));
    match (var(CLIENT_CERT_ENV), var(CLIENT_KEY_ENV)) {
        (Some(cert), Some(key)) => {
            config = config.identity(Identity::from_pem(
                read(&cert, CLIENT_CERT_ENV)?,
                read(&key, CLIENT_KEY_ENV)?,
            ));
        }
        (None, None) => {}
        _ => anyhow::bail!("{CLIENT_CERT_ENV} and {CLIENT_KEY_ENV}: set both or neither"),
    }
    endpoint
        .tls_config(config)
        .context("cannot configure TLS for the service")
}
